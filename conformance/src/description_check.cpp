// mechanism.description.
#include <set>

#include "mechanism_support.hpp"
#include "mechsim/conformance/mechanism_checks.hpp"
#include "si_units.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

void checkCoordinates(const std::string& list, const std::vector<Coordinate>& cs, std::vector<std::string>& problems) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if (cs[i].name.empty()) problems.push_back(list + " #" + std::to_string(i) + " has no name");
    else if (!names.insert(cs[i].name).second) problems.push_back(list + ": '" + cs[i].name + "' is listed twice");
    if (std::string why; !isSiUnit(cs[i].unit, why)) problems.push_back(list + " '" + cs[i].name + "': " + why);
  }
}

}  // namespace

Finding checkDescription(const MechanismFactory& make) {
  auto m = make();
  if (!m) return failed("createMechanism returned no instance");
  const MechanismDescription& d = m->description();
  std::vector<std::string> problems;
  if (d.name.empty()) problems.push_back("the mechanism has no name");
  checkCoordinates("positionCoordinates", d.positionCoordinates, problems);
  checkCoordinates("velocityCoordinates", d.velocityCoordinates, problems);
  checkCoordinates("taskCoordinates", d.taskCoordinates, problems);
  checkCoordinates("efforts", d.efforts, problems);
  checkCoordinates("externalLoads", d.externalLoads, problems);
  const auto nq = d.positionCoordinates.size(), nv = d.velocityCoordinates.size(), nx = d.taskCoordinates.size();
  if (nv == 0 || nx == 0) problems.push_back("no velocity or no task coordinates");
  if (nq < nv) problems.push_back("fewer position than velocity coordinates");
  std::size_t actuated = 0;
  for (const auto& c : d.velocityCoordinates) actuated += c.actuated;
  if (actuated != d.efforts.size())
    problems.push_back(std::to_string(actuated) + " actuated velocity coordinates but " +
                       std::to_string(d.efforts.size()) + " efforts (one effort per actuated coordinate, in order)");

  const auto samples = m->samples();
  const int rejected = m->rejectedSamples();
  if (rejected < 1) problems.push_back("rejectedSamples() is " + std::to_string(rejected) + "; at least one sample must be unreachable");
  if (rejected >= static_cast<int>(samples.size()))
    problems.push_back(std::to_string(samples.size()) + " samples, " + std::to_string(rejected) +
                       " rejected: at least one must be reachable");
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    const auto n = static_cast<Eigen::Index>(nx);
    if (s.position.size() != n || s.velocity.size() != n || s.acceleration.size() != n)
      problems.push_back("sample " + std::to_string(i) + " does not have " + std::to_string(nx) +
                         " position, velocity and acceleration entries");
    else if (!s.position.allFinite() || !s.velocity.allFinite() || !s.acceleration.allFinite())
      problems.push_back("sample " + std::to_string(i) + " is not finite");
  }

  for (const auto& set : d.parameterSets)
    if (auto e = outcomeError("useParameterSet(\"" + set + "\")", m->useParameterSet(set)); !e.empty()) problems.push_back(e);
  if (m->useParameterSet("no-such-parameter-set"))
    problems.push_back("useParameterSet(\"no-such-parameter-set\") succeeded");
  if (m->setParameter("no.such.parameter", 1.0)) problems.push_back("setParameter(\"no.such.parameter\", 1) succeeded");
  if (!d.parameterSets.empty()) m->useParameterSet(d.parameterSets.front());

  const DaeModel* dae = m->dae();
  if (dae == nullptr) {
    problems.push_back("dae() returned no DAE model");
  } else {
    const Eigen::VectorXd ids = dae->differentialIds();
    if (dae->size() <= 0 || ids.size() != dae->size())
      problems.push_back("dae() has size " + std::to_string(dae->size()) + " but " + std::to_string(ids.size()) +
                         " differential ids");
    for (Eigen::Index i = 0; i < ids.size(); ++i)
      if (ids[i] != 0.0 && ids[i] != 1.0) {
        problems.push_back("differential id " + std::to_string(i) + " is " + str(ids[i]) + ", not 0 or 1");
        break;
      }
    Eigen::VectorXd u;
    if (auto e = daeInputs(*dae, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d.efforts.size())),
                           Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d.externalLoads.size())), u);
        !e.empty())
      problems.push_back(e);
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed("'" + d.name + "': nq = " + std::to_string(nq) + ", nv = " + std::to_string(nv) + ", " +
                std::to_string(d.efforts.size()) + " efforts, " + std::to_string(samples.size()) + " samples (" +
                std::to_string(rejected) + " unreachable)");
}

}  // namespace mechsim::conformance
