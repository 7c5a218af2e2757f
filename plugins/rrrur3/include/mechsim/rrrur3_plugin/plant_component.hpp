#pragma once
// rrrur3.plant: the forward-dynamics DAE (GGL index 2, IDA) of rrrur3.md §8 driven by the six actuator
// torques (held over each step) and the external load. It starts at rest (or at initial.* rates) at
// the pose initial.* on the branch codes, assembled by IK. Outputs depend on the state only:
// platform position, orientation (unit quaternion w, x, y, z: Euler angles are never recovered, rrrur3.md
// §8.6), velocity and angular velocity (world), the 18 joint positions and velocities, the constraint
// residual max(|Φ|, |G v|) and the total energy.
#include <memory>

#include "mechsim/rrrur3/forward_dynamics.hpp"
#include "mechsim/rrrur3_plugin/rrrur3_component.hpp"
#include "mechsim/sdk/solver_statistics.hpp"

namespace mechsim::rrrur3_plugin {

class PlantComponent final : public Rrrur3Component {
 public:
  static constexpr const char* kKind = "rrrur3.plant";
  static constexpr const char* kDescription = "rrrur3 forward dynamics (GGL index-2 DAE integrated by SUNDIALS IDA)";
  PlantComponent();

 private:
  void onEnterInitialization(double tolerance, double startTime, double stopTime) override;
  void onExitInitialization() override;
  void step(double currentTime, double stepSize) override;
  std::vector<double> saveInternalState() const override;
  void restoreInternalState(const std::vector<double>& values) override;
  void publish();

  std::array<double, 12> initial_{};  // pose and rates (x, y, z, alpha, beta, gamma and their rates)
  std::array<double, 6> torque_{};
  std::array<double, 13> platform_{};  // position 3, quaternion 4, velocity 3, angular velocity 3
  std::array<double, 3> zyz_{};        // the orientation as Z-Y-Z angles, for the pose port
  std::array<double, 36> joints_{};
  double residual_ = 0.0, energy_ = 0.0;
  double tolerance_ = 0.0;
  bool restartOnInputChange_ = false;
  double jacobianReuse_ = sdk::kPlantJacobianReuse;
  sdk::SolverStatistics solver_;
  std::unique_ptr<rrrur3::Plant> plant_;
};

}  // namespace mechsim::rrrur3_plugin
