#include "mechsim/humanoid/balance.hpp"

#include <algorithm>
#include <cmath>

namespace mechsim::humanoid {

ZmpExcursion zmpExcursion(const HumanoidModel& model, const GaitParameters& gp, double dt) {
  HumanoidParameters physical = model.parameters();
  physical.idMode = IdMode::physical;
  const HumanoidModel m(physical);
  LegIk ik(m);
  HumanoidInverseDynamics id(m, IdMethod::rnea);  // the ZMP needs only the base rows; RNEA is the cheaper pass
  const Gait gait(gp);
  ZmpExcursion z;
  z.insideSole = true;
  z.minForward = INFINITY;
  z.maxForward = -INFINITY;
  z.minMargin = INFINITY;
  const int n = static_cast<int>(std::floor(gait.endTime() / dt + 1e-9));
  Eigen::VectorXd q, v, a;
  InverseDynamicsResult r;
  for (int i = 0; i <= n; ++i) {
    const GaitSample g = gait.sample(std::min(i * dt, gait.endTime()));
    const IkTarget target = g.ikTarget();
    ik.solve(target, IkLevel::acceleration, q, v, a);
    id.compute(q, v, a, g.stance, r);
    const int st = g.stance[0] ? 0 : 1;
    const ContactWrench& w = r.foot[st];
    // Flat foot: the sole point S is straight below the ankle centre on z = 0.
    const Eigen::Vector3d S(g.ankle[st].position.x(), g.ankle[st].position.y(), 0.0);
    const Eigen::Vector3d e = w.cop - S;
    z.maxLateral = std::max(z.maxLateral, w.copDefined ? std::abs(e.y()) : INFINITY);
    z.minForward = std::min(z.minForward, w.copDefined ? e.x() : -INFINITY);
    z.maxForward = std::max(z.maxForward, w.copDefined ? e.x() : INFINITY);
    z.minMargin = std::min(z.minMargin, w.soleMargin);
    z.insideSole = z.insideSole && w.normalPositive && w.copInsideSole;
  }
  return z;
}

double balancedSwayPivot(const HumanoidModel& model, GaitParameters gp, double dt) {
  auto cost = [&](double A) {  // minimised
    gp.swayPivot = A;
    return -zmpExcursion(model, gp, dt).minMargin;
  };
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = 0.0, hi = 2.0 * gp.lateralHalfWidth;
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo), f1 = cost(x1), f2 = cost(x2);
  while (hi - lo > 1e-5) {  // 10 µm on the pivot is far below the sole size
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = cost(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = cost(x2);
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace mechsim::humanoid
