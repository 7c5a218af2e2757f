// rus6 parameters as data: the two named sets (rus6.md §4.6), overrides by name, the dependent-value check
// of rus6.md §4.5 and the rus6.md §7.6 refusal of non-physical inertias.
#include <gtest/gtest.h>

#include <set>

#include "mechsim/core/error.hpp"
#include "mechsim/rus6/model.hpp"

namespace {

using namespace mechsim::rus6;
using mechsim::core::InvalidInputError;

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Rus6Parameters, SetsDifferOnlyInTheInertiasOfSection4_6) {
  const Parameters t = parameterSet("thesis"), d = parameterSet("default");
  EXPECT_EQ(t.I25.diagonal(), Eigen::Vector3d(1e-4, 3.8e-3, 3.8e-3));
  EXPECT_EQ(d.I25.diagonal(), Eigen::Vector3d(3.8e-3, 1e-4, 3.8e-3));
  EXPECT_EQ(d.I38.diagonal(), Eigen::Vector3d(2.2575e-2, 1.5e-4, 2.2575e-2));
  EXPECT_EQ(d.Ipp, Eigen::Matrix3d(Eigen::Vector3d(0.0225, 0.0225, 0.045).asDiagonal()));
  EXPECT_EQ(t.Ipp(1, 2), -5.7e-1);
  EXPECT_EQ(t.Icp, d.Icp);
  for (const Parameters* p : {&t, &d}) {
    EXPECT_EQ(p->g, 9.81);
    EXPECT_EQ(p->ft, 0.0);
    EXPECT_EQ(p->legs[2].delta4, 60 * M_PI / 180);  // erratum T9
    EXPECT_EQ(p->legs[0].lb, 0.075);
    EXPECT_EQ(p->legs[0].ld, 0.15);
  }
  EXPECT_NE(messageOf([] { parameterSet("physical"); }).find("known: 'default', 'thesis'"), std::string::npos);
}

TEST(Rus6Parameters, OverridesByNameKeepDependentsAndSymmetry) {
  Parameters p = parameterSet("default");
  setParameter(p, "leg3.d6", 0.16);
  EXPECT_EQ(p.legs[2].d6, 0.16);
  EXPECT_DOUBLE_EQ(p.legs[2].lb, 0.16 - 0.075);  // dependent arm follows its primary
  EXPECT_EQ(p.legs[0].d6, 0.15);
  setParameter(p, "d9", 0.31);  // every leg
  for (const LegGeometry& leg : p.legs) EXPECT_DOUBLE_EQ(leg.ld, 0.31 - 0.15);
  setParameter(p, "I_pp.xy", 1e-3);
  EXPECT_EQ(p.Ipp(0, 1), 1e-3);
  EXPECT_EQ(p.Ipp(1, 0), 1e-3);
  setParameter(p, "g", 0.0);
  EXPECT_EQ(getParameter(p, "g"), 0.0);
  EXPECT_EQ(getParameter(p, "leg3.d6"), 0.16);
  EXPECT_NO_THROW(Model{p});
  EXPECT_THROW(setParameter(p, "leg7.d6", 0.1), InvalidInputError);
  EXPECT_THROW(setParameter(p, "g", NAN), InvalidInputError);
  EXPECT_NE(messageOf([&] { setParameter(p, "mass", 1.0); }).find("'mass'"), std::string::npos);
  for (const std::string& name : parameterNames()) EXPECT_NO_THROW(getParameter(p, name)) << name;
}

TEST(Rus6Parameters, InconsistentDependentValueIsRejectedByName) {
  Parameters p = parameterSet("thesis");
  setParameter(p, "leg4.l_b", 0.075 + 2e-12);  // beyond the 1e-12 m tolerance of rus6.md §4.5
  const std::string why = messageOf([&] { Model{p}; });
  EXPECT_NE(why.find("leg 4: l_b"), std::string::npos) << why;
  EXPECT_NE(why.find("d6 - d_G2"), std::string::npos) << why;
  setParameter(p, "leg4.l_b", 0.075 + 5e-13);  // within tolerance
  EXPECT_NO_THROW(Model{p});
  setParameter(p, "m_c", -1.0);
  EXPECT_NE(messageOf([&] { Model{p}; }).find("m_c"), std::string::npos);
}

TEST(Rus6Parameters, ForwardDynamicsRefusesTheThesisPlatformInertia) {
  const std::string why = messageOf([] { requirePhysicalInertias(parameterSet("thesis")); });
  EXPECT_NE(why.find("rus6 forward dynamics refused for parameter set 'thesis'"), std::string::npos) << why;
  EXPECT_NE(why.find("platform inertia I_pp (verbatim from the RUS thesis §3.12) is not positive definite"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("mass matrix is indefinite"), std::string::npos) << why;
  EXPECT_NE(why.find("'default'"), std::string::npos) << why;
  EXPECT_NO_THROW(requirePhysicalInertias(parameterSet("default")));
  // A positive definite I_pp that breaks the triangle inequality is refused as well.
  Parameters p = parameterSet("default");
  p.Ipp = Eigen::Vector3d(0.01, 0.01, 0.05).asDiagonal();
  const std::string triangle = messageOf([&] { requirePhysicalInertias(p); });
  EXPECT_NE(triangle.find("triangle inequality"), std::string::npos) << triangle;
}

}  // namespace

namespace {

// The units the variable tables (and exported FMUs) show come from the model's own table, one per
// kind of quantity of rus6.md §4; the inertia tensors once showed "m" from a rule on the name.
TEST(Rus6Parameters, EveryNameHasItsSiUnit) {
  const std::pair<const char*, const char*> expected[] = {
      {"g", "m/s2"},       {"f_t", "N"},           {"m_t", "N.m"},      {"m_p", "kg"},   {"m2", "kg"},
      {"d_G3", "m"},       {"leg3.delta4", "rad"}, {"delta13", "rad"},  {"leg6.d9", "m"}, {"l_a", "m"},
      {"I25.xx", "kg.m2"}, {"I_pp.yz", "kg.m2"},   {"I_cp.zz", "kg.m2"}, {"l_t.x", "m"}, {"eps_II", "1"}};
  for (const auto& [name, unit] : expected) EXPECT_EQ(parameterUnit(name), unit) << name;
  const std::set<std::string> si = {"m", "rad", "kg", "kg.m2", "N", "N.m", "m/s2", "1"};
  for (const auto& name : parameterNames()) EXPECT_TRUE(si.count(parameterUnit(name))) << name;
  EXPECT_THROW(parameterUnit("I25.xw"), InvalidInputError);
}

}  // namespace
