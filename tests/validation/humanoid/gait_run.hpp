#pragma once
// Inverse dynamics (thesis or physical mode, from the model's parameters) sampled along a gait.
#include <vector>

#include "mechsim/humanoid/gait.hpp"
#include "mechsim/humanoid/inverse_dynamics.hpp"

namespace mechsim::test {

struct GaitRun {
  std::vector<double> t;
  std::vector<humanoid::InverseDynamicsResult> r;
  std::vector<humanoid::GaitSample> g;
  std::vector<Eigen::VectorXd> q;  // joint positions (29)
};

inline GaitRun runGait(const humanoid::HumanoidModel& model, const humanoid::GaitParameters& gp, double dt = 0.01) {
  humanoid::LegIk ik(model);
  humanoid::HumanoidInverseDynamics id(model);
  const humanoid::Gait gait(gp);
  GaitRun run;
  for (double t = 0.0; t <= gait.endTime() + 1e-12; t += dt) {
    const humanoid::GaitSample g = gait.sample(t);
    const humanoid::IkTarget target = g.ikTarget();
    Eigen::VectorXd q, v, a;
    ik.solve(target, humanoid::IkLevel::acceleration, q, v, a);
    humanoid::InverseDynamicsResult r;
    id.compute(q, v, a, g.stance, r);
    run.t.push_back(t);
    run.r.push_back(r);
    run.g.push_back(g);
    run.q.push_back(q);
  }
  return run;
}

}  // namespace mechsim::test
