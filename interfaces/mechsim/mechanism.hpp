#pragma once
// The Mechanism contract: the robotics API a library user calls directly (no value references).
//
// All vectors are Eigen column vectors in the coordinate order the description lists. Orientation
// task coordinates are Z-Y-Z Euler angles (rad); quaternions in any array are scalar-first (w,x,y,z).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mechsim/status.hpp"

namespace mechsim {

struct Coordinate {
  std::string name;  // e.g. "leg3.theta5", "platform.alpha"
  std::string unit;  // SI
  bool actuated = false;
};

struct MechanismDescription {
  std::string name;
  // Generalized positions q (size nq) and velocities v (size nv). nq > nv only when a quaternion is
  // part of q (humanoid pelvis); velocityCoordinates then names the nv entries of v.
  std::vector<Coordinate> positionCoordinates;
  std::vector<Coordinate> velocityCoordinates;
  std::vector<Coordinate> taskCoordinates;   // e.g. x, y, z, alpha, beta, gamma (Z-Y-Z)
  std::vector<Coordinate> efforts;           // actuated efforts, in the order inverseDynamics returns
  std::vector<Coordinate> externalLoads;     // e.g. tool force and moment
  std::vector<std::string> branchNames;      // one per leg/chain that has an assembly branch
  std::vector<std::string> parameterSets;    // e.g. "default", "thesis"
};

struct TaskState {
  Eigen::VectorXd position, velocity, acceleration;
};

struct JointState {
  Eigen::VectorXd q, v, a;  // sizes nq, nv, nv
};

// Assembly branch per leg/chain (description().branchNames order); empty = each leg's default.
using Branch = std::vector<int>;

struct Efforts {
  Eigen::VectorXd actuated;    // description().efforts order
  Eigen::VectorXd reactions;   // joint reaction components, where the formulation provides them
  std::vector<std::string> reactionNames;
};

// The outcome of a call: ok, or an error whose message names the element and the reason.
struct Outcome {
  Status status = Status::ok;
  std::string message;
  explicit operator bool() const noexcept { return succeeded(status); }
  static Outcome success() { return {}; }
  static Outcome failure(std::string why, Status s = Status::error) { return {s, std::move(why)}; }
};

// The visual description (for replays such as `mechsim animate`): the rigid bodies of the mechanism
// and simple shapes fixed to them. Sizes and placements follow the parameter set in use.
struct BodyPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();                  // origin of the frame (m)
  // Unit quaternion (w,x,y,z) rotating this frame's coordinates into the enclosing frame's: the
  // world for a body pose, the body for a shape placement.
  Eigen::Vector4d orientation = Eigen::Vector4d(1.0, 0.0, 0.0, 0.0);
};

enum class ShapeKind { box, cylinder, sphere, capsule };

struct Shape {
  ShapeKind kind = ShapeKind::box;
  // box: edge lengths (x, y, z). cylinder: (radius, radius, length) along the shape's z axis.
  // capsule: the same, length of the cylindrical part (a hemisphere of the radius caps each end).
  // sphere: (radius, radius, radius).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  BodyPose placement;             // the shape's centre frame in the body frame
  std::uint32_t colour = 0x808080;  // 0xRRGGBB
  // A box whose −z face is a sole: where it lies on the ground it is part of the support polygon.
  bool sole = false;
};

struct VisualBody {
  std::string name;    // e.g. "leg3.rod"
  std::string parent;  // the body it is jointed to, or "world"
  std::vector<Shape> shapes;
};

struct VisualDescription {
  std::vector<VisualBody> bodies;
  std::size_t traced = 0;  // the body whose path a replay draws (platform, pelvis, slider)
};

// A DAE F(t, y, y', u) = 0 for IDA in stabilized index-2 (GGL) form, as the mechanism sets it up.
class DaeModel {
 public:
  virtual ~DaeModel() = default;
  virtual int size() const noexcept = 0;
  virtual int inputSize() const noexcept = 0;
  // 1 for differential components of y, 0 for algebraic ones (multipliers).
  virtual Eigen::VectorXd differentialIds() const = 0;
  // Residual at (t, y, y') with inputs u held; a failed Outcome says why if it cannot be formed.
  virtual Outcome residual(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                           const Eigen::VectorXd& u, Eigen::VectorXd& r) const noexcept = 0;
  // y, y' that satisfy all constraints at the joint state (from IK) under inputs u.
  virtual Outcome consistentInitialValues(const JointState& joints, const Eigen::VectorXd& u,
                                          Eigen::VectorXd& y, Eigen::VectorXd& yp) const noexcept = 0;
  // Joint state (q, v, a) read back from y, y'.
  virtual Outcome jointState(const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                             JointState& joints) const noexcept = 0;
  // Max-norm of the position and velocity constraint residuals, for monitoring.
  virtual double constraintResidual(const Eigen::VectorXd& y) const noexcept = 0;
  // Kinetic + potential energy (J).
  virtual double energy(const Eigen::VectorXd& y) const noexcept = 0;
};

class Mechanism {
 public:
  virtual ~Mechanism() = default;

  virtual const MechanismDescription& description() const noexcept = 0;
  // Select a named parameter set, then override single parameters by name (SI units).
  virtual Outcome useParameterSet(const std::string& name) noexcept = 0;
  virtual Outcome setParameter(const std::string& name, double value) noexcept = 0;

  // Task position/velocity/acceleration → all joint positions/velocities/accelerations.
  virtual Outcome inverseKinematics(const TaskState& task, const Branch& branch,
                                    JointState& joints) noexcept = 0;
  // Forward kinematics: joint positions → task coordinates (the inverse of IK's position part).
  virtual Outcome forwardKinematics(const JointState& joints, TaskState& task) noexcept = 0;
  // Joint state (+ external loads) → actuator efforts (and reactions where available).
  virtual Outcome inverseDynamics(const JointState& joints, const Eigen::VectorXd& externalLoad,
                                  Efforts& efforts) noexcept = 0;
  // Instantaneous forward dynamics: (q, v), efforts and loads → a (the joint accelerations).
  virtual Outcome forwardDynamics(const JointState& joints, const Eigen::VectorXd& actuated,
                                  const Eigen::VectorXd& externalLoad, Eigen::VectorXd& a) noexcept = 0;
  // Kinetic + potential energy of a joint state (J).
  virtual Outcome energy(const JointState& joints, double& value) noexcept = 0;
  // The DAE the plant integrates; owned by the mechanism, valid until the next parameter change.
  // nullptr when the parameter set in use cannot be integrated (e.g. rus6's `thesis` set, whose
  // inertias are not physical).
  virtual const DaeModel* dae() noexcept = 0;

  // The bodies and their shapes for the parameter set in use (valid until the next parameter change).
  virtual const VisualDescription& visuals() const noexcept = 0;
  // World pose of every body of visuals() (same order) at the joint positions joints.q, from the
  // mechanism's own forward kinematics. Refuses q that does not close the mechanism's loops.
  virtual Outcome bodyPoses(const JointState& joints, std::vector<BodyPose>& poses) noexcept = 0;

  // Sample task points for conformance checks; the last `rejectedSamples()` must be refused by IK.
  virtual std::vector<TaskState> samples() const = 0;
  virtual int rejectedSamples() const noexcept = 0;
};

}  // namespace mechsim
