#include "mechsim/humanoid_plugin/plant_component.hpp"

#include <cmath>

#include "mechsim/core/error.hpp"
#include "mechsim/core/tree_kinematics.hpp"
#include "mechsim/humanoid/inverse_dynamics.hpp"
#include "mechsim/humanoid/zyz.hpp"

namespace mechsim::humanoid_plugin {

PlantComponent::PlantComponent() : HumanoidComponent(kKind, kDescription) {
  declareModelParameters();
  addParameter("fd.rtol", &rtol_, "1", "IDA relative tolerance");
  addParameter("fd.atol", &atol_, "1", "IDA absolute tolerance of q and v");
  asEnumeration(addParameter("contact.mode", &contactMode_, "ground contact"),
                {{"alternating", 0, "alternating stance weld"}, {"none", 1, "none (flight)"}});
  addParameter("contact.step_time", &stepTime_, "s", "support exchange every step_time");
  asEnumeration(addParameter("contact.first_stance", &firstStance_, "the foot welded first"),
                {{"left", 0, "left foot"}, {"right", 1, "right foot"}});
  const auto& names = jointNames();
  std::vector<ValueRef> tau, iq, iv;
  for (std::size_t j = 0; j < names.size(); ++j)
    tau.push_back(addInput(names[j] + ".tau", &tau_[j], "N.m", "joint torque (a locked toe's adds to its lock)"));
  addPort("tau", Causality::input, tau);
  std::vector<ValueRef> init = declareFrame("init.pelvis", "init.pelvis", Causality::input, initPelvis_,
                                            "initial pelvis (read at exitInitialization)", {}, false);
  // Value references in humanoid.md §5 order: all positions, then all rates.
  for (std::size_t j = 0; j < names.size(); ++j)
    iq.push_back(addInput("init." + names[j], &init_.q[j], "rad", "initial joint angle (read at exitInitialization)"));
  for (std::size_t j = 0; j < names.size(); ++j)
    iv.push_back(addInput("init." + names[j] + ".dot", &init_.v[j], "rad/s", "initial joint rate (read at exitInitialization)"));
  addPort("init.joints", Causality::input, iq);
  addPort("init.joint_rates", Causality::input, iv);
  init.insert(init.end(), iq.begin(), iq.end());
  init.insert(init.end(), iv.begin(), iv.end());

  declareFrame("pelvis", "pelvis", Causality::output, pelvis_, "pelvis point c", init, false);
  addOutput("pelvis.phi", &zyz_[0], "rad", "pelvis ZYZ phi (psi = 0 and phi the whole yaw at theta = 0)",
            sdk::dependsOn(init));
  addOutput("pelvis.theta", &zyz_[1], "rad", "pelvis ZYZ theta", sdk::dependsOn(init));
  addOutput("pelvis.psi", &zyz_[2], "rad", "pelvis ZYZ psi", sdk::dependsOn(init));
  std::vector<ValueRef> q, v;
  for (std::size_t j = 0; j < names.size(); ++j)
    q.push_back(addOutput(names[j], &joints_.q[j], "rad", "joint angle", sdk::dependsOn(init)));
  for (std::size_t j = 0; j < names.size(); ++j)
    v.push_back(addOutput(names[j] + ".dot", &joints_.v[j], "rad/s", "joint rate", sdk::dependsOn(init)));
  addPort("joints", Causality::output, q);
  addPort("joint_rates", Causality::output, v);
  // The weld force is algebraic: it answers the torques applied at the same instant (direct
  // feedthrough), so that at t0 and at a support exchange it is that of the torques about to act,
  // not of those held over the step before.
  std::vector<ValueRef> contact = init;
  contact.insert(contact.end(), tau.begin(), tau.end());
  static const char* wrenchNames[] = {"nx", "ny", "nz", "fx", "fy", "fz"};
  std::vector<ValueRef> w;
  for (int i = 0; i < 6; ++i)
    w.push_back(addOutput(std::string("ground.") + wrenchNames[i], &wrench_[static_cast<std::size_t>(i)],
                          i < 3 ? "N.m" : "N",
                          "weld wrench on the stance foot under the current torques (moment about S; force; world)",
                          sdk::dependsOn(contact)));
  addPort("ground", Causality::output, w);
  declareContactMonitors(monitors_, "ZMP = centre of pressure of the stance foot (world); see zmp.defined",
                         "true if the stance normal force is > contact.min_normal_force", contact);
  addPort("stance", Causality::output,
          {addOutput("left.stance", &stance_[0], "true while the left foot is welded", sdk::dependsOn(init)),
           addOutput("right.stance", &stance_[1], "true while the right foot is welded", sdk::dependsOn(init))});
  addOutput("constraint_residual", &residual_, "1", "max |Phi|, |J nu| (m, rad, m/s, rad/s)", sdk::dependsOn(init));
  addOutput("quat_norm_error", &normError_, "1", "|quat| - 1 (kept by the kinematics)", sdk::dependsOn(init));
  addOutput("energy", &energy_, "J", "kinetic + potential energy", sdk::dependsOn(init));
  addOutput("impact_velocity", &impact_, "m/s", "|J nu-| at the last support exchange", sdk::dependsOn(init));
  addOutput(
      "zmp.defined", &zmpDefined_,
      "true if a ZMP exists (stance normal force > contact.min_normal_force); false: zmp.* is the stance sole point S "
      "(the pelvis point c on the ground in flight), not a ZMP",
      sdk::dependsOn(contact));
  addOutput("init.velocity_projection", &initVelocityProjection_, "m/s",
            "|J nu0|: the weld and lock velocity violation of init.* removed at t0 (kinetic-metric projection)",
            sdk::dependsOn(init));
  addOutput("init.position_projection", &initPositionProjection_, "rad",
            "max |dq| of init.* to satisfy the toe locks (the weld is taken where the stance foot starts)",
            sdk::dependsOn(init));
  // Declared last so that the value references above stay those of earlier versions.
  static const char* angleNames[] = {"phi", "theta", "psi"};
  for (std::size_t i = 0; i < 3; ++i) {
    const ValueRef rate = addOutput(std::string("pelvis.") + angleNames[i] + ".dot", &zyzRates_[i], "rad/s",
                                    std::string("pelvis ZYZ rate d") + angleNames[i] +
                                        "/dt = (E^-1 omega); NaN where |sin theta| < zyz.singular_tol",
                                    sdk::dependsOn(init));
    // The upright pelvis of every walk is at the singularity: only a reader of the rates is told.
    explainUndefined(rate, [this] { return zyzSingularWarning(); });
  }
  // Declared after everything else so that earlier value references stay those of version 1.1.
  addParameter("fd.jacobian_reuse", &jacobianReuse_, "1", sdk::kJacobianReuseDescription);
  declareSolverStatistics(solver_);
}

void PlantComponent::onEnterInitialization(double, double startTime, double) {
  // contact.mode and contact.first_stance are Enumerations: setInt64 admits only their items.
  if (!(rtol_ > 0) || !(atol_ > 0)) throw core::InvalidInputError("parameters 'fd.rtol' and 'fd.atol' must be > 0");
  sdk::requireJacobianReuse("fd.jacobian_reuse", jacobianReuse_);
  model_ = std::make_unique<humanoid::HumanoidModel>(modelParameters());
  humanoid::ForwardDynamicsOptions o;
  o.rtol = rtol_;
  o.atol = atol_;
  o.jacobianReuseCjChange = jacobianReuse_;
  o.contact = contactMode_ == 0 ? humanoid::ContactMode::alternating : humanoid::ContactMode::none;
  o.stepTime = stepTime_;
  o.firstStance = firstStance_ == 0 ? humanoid::Side::left : humanoid::Side::right;
  fd_ = std::make_unique<humanoid::HumanoidForwardDynamics>(*model_, o);
  data_ = std::make_unique<core::TreeData>(model_->tree());
  t0_ = startTime;
}

Eigen::VectorXd PlantComponent::torques() const {
  return Eigen::Map<const Eigen::VectorXd>(tau_.data(), humanoid::kJoints);
}

void PlantComponent::onExitInitialization() {
  const humanoid::FrameMotion c = toMotion(initPelvis_, "init.pelvis");
  const Eigen::Quaterniond quat(c.Q);
  Eigen::VectorXd q(humanoid::kNq), v(humanoid::kNv);
  q.head<4>() << quat.w(), quat.x(), quat.y(), quat.z();
  q.segment<3>(4) = c.position;
  v << c.omega, c.velocity, Eigen::Map<const Eigen::VectorXd>(init_.v.data(), humanoid::kJoints);
  q.tail<humanoid::kJoints>() = Eigen::Map<const Eigen::VectorXd>(init_.q.data(), humanoid::kJoints);
  fd_->initialize(t0_, q, v, torques());
  initVelocityProjection_ = fd_->initialProjection().impactVelocity;
  initPositionProjection_ = fd_->initialPositionCorrection();
  updateStateOutputs();
}

void PlantComponent::step(double t, double h) {
  fd_->setInput(torques());
  fd_->advanceTo(t + h);
  updateStateOutputs();
}

void PlantComponent::updateStateOutputs() {
  const Eigen::VectorXd q = fd_->q(), v = fd_->v();
  humanoid::FrameMotion c;
  c.Q = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  c.position = q.segment<3>(4);
  c.omega = v.head<3>();
  c.velocity = v.segment<3>(3);
  fromMotion(c, pelvis_);
  const double tol = model_->parameters().zyzSingularTol;
  const humanoid::ZyzAngles zyz = humanoid::matrixToZyzInterface(c.Q, tol);
  const humanoid::ZyzRates rates = humanoid::angularVelocityToZyzInterface(zyz.angles, c.omega, tol);
  for (std::size_t i = 0; i < 3; ++i) {
    zyz_[i] = zyz.angles[static_cast<int>(i)];
    zyzRates_[i] = rates.rates[static_cast<int>(i)];
  }
  for (int j = 0; j < humanoid::kJoints; ++j) {
    joints_.q[static_cast<std::size_t>(j)] = q[7 + j];
    joints_.v[static_cast<std::size_t>(j)] = v[6 + j];
  }
  const std::optional<humanoid::Side> st = fd_->stance();
  stance_[0] = st == humanoid::Side::left;
  stance_[1] = st == humanoid::Side::right;
  residual_ = fd_->constraintResidual();
  normError_ = q.head<4>().norm() - 1.0;
  energy_ = fd_->energy();
  impact_ = fd_->impacts().empty() ? 0.0 : fd_->impacts().back().impactVelocity;
  solver_.set(fd_->statistics());
}

std::string PlantComponent::zyzSingularWarning() const {
  return humanoid::zyzRatesWarning("pelvis", zyz_[1], model_->parameters().zyzSingularTol) +
         " (quaternion and omega outputs stay valid)";
}

void PlantComponent::evaluateOutputs() {
  const Eigen::VectorXd q = fd_->q();
  const std::optional<humanoid::Side> st = fd_->stance();
  humanoid::ContactWrench w;
  if (st) {
    const core::Vector6d g = fd_->system().groundWrench(q, fd_->lambdaUnder(torques()).head<6>());
    w.active = true;
    w.moment = g.head<3>();
    w.force = g.tail<3>();
    core::forwardKinematics(model_->tree(), *data_, q);
    const humanoid::LegPoints pts = humanoid::legPoints(*model_, *data_, *st);
    humanoid::evaluateContact(model_->parameters(), pts.sole, data_->R[static_cast<std::size_t>(model_->leg(*st).foot)], w);
  } else {
    w.cop << q.segment<2>(4), 0.0;  // flight: no ZMP
    w.soleMargin = -INFINITY;
  }
  for (int i = 0; i < 3; ++i) {
    wrench_[static_cast<std::size_t>(i)] = w.moment[i];
    wrench_[static_cast<std::size_t>(3 + i)] = w.force[i];
  }
  zmpDefined_ = w.copDefined;
  monitors_.set(w.cop, w.normalPositive, w.copInsideSole, w.withinFriction, w.soleMargin);
}

std::vector<double> PlantComponent::saveInternalState() const { return fd_->saveState(); }

void PlantComponent::restoreInternalState(const std::vector<double>& values) {
  fd_->restoreState(values);
  updateStateOutputs();
}

}  // namespace mechsim::humanoid_plugin
