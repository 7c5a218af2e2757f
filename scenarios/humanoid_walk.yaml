# Two steps (0-1 s) of the balanced R1 gait tracked in closed loop: the gait (with the lateral sway
# whose amplitude maximises the smallest distance of the full-model ZMP from the stance sole's edges)
# through the leg IK gives the joint references; a joint-space PD law with feedforward commands the
# joint accelerations; physical-mode inverse dynamics (RNEA, pelvis acceleration from the stance weld)
# turns them into the 22 torques on the measured state; the plant integrates the GGL DAE with the
# stance foot welded and the support switched at 0.5 s. Arms and trunk are held at zero.
# ZMP path: id.zmp is the ZMP of the torques computed at each instant on the measured state (the
# planned one plus the PD correction); plant.zmp is that of the weld force the plant carries under
# those torques (a feedthrough output, so it answers the torques of the same instant, also at t0 and
# at the support exchanges); the two agree to round-off. Both use the model's default sole (heel
# 0.05 m behind S, toe 0.256 m ahead, half width 0.045 m). The balanced sway keeps the planned ZMP
# 0.53 mm inside its nearest edges (the heel ~0.02 s after each exchange, and the sides); in closed
# loop the smallest margin is 0.17 mm (at t = 0.829 s), so the default sole holds throughout, narrowly.
# The upright pelvis is the ZYZ singularity (theta_c = 0, humanoid.md §7), where pelvis.psi = 0 and
# pelvis.phi.dot/theta.dot/psi.dot are NaN; they are not recorded (quaternion and omega are), so the run
# has no warning (recording them would give one, once).
# Torques: between the support exchanges they are as smooth as those of the planned motion
# (mean |second difference| / |first difference| 0.020 per 1 ms row; one-step loop gain
# -(kd h + kp h^2/2) = -0.04, far from the -1 of an oscillation); at the exchanges they jump with the
# planned torques (~810 N.m summed over the joints: the weld moves to the other foot and the pendulum
# acceleration switches). tests/validation/humanoid checks both.
experiment:
  start: 0
  stop: 1
  step: 0.001

components:
  - name: gait
    kind: trajectory.gait
    parameters:
      gait.balanced: true
  - name: ik
    kind: humanoid.ik
  - name: pd
    kind: controller.pd22
    parameters:
      kp: 400         # natural frequency 20 rad/s, critically damped
      kd: 40
  - name: id
    kind: humanoid.inverse_dynamics
    parameters:
      id.method: rnea
      id.base_acceleration: stance_weld
  - name: plant
    kind: humanoid.plant

connections:
  - gait.pelvis -> ik.pelvis
  - gait.pelvis_rate -> ik.pelvis_rate
  - gait.pelvis_acc -> ik.pelvis_acc
  - gait.left.foot -> ik.left.foot
  - gait.left.foot_rate -> ik.left.foot_rate
  - gait.left.foot_acc -> ik.left.foot_acc
  - gait.right.foot -> ik.right.foot
  - gait.right.foot_rate -> ik.right.foot_rate
  - gait.right.foot_acc -> ik.right.foot_acc
  - ik.joints -> pd.x_d
  - ik.joint_rates -> pd.v_d
  - ik.joint_accelerations -> pd.a_d
  - plant.joints -> pd.x
  - plant.joint_rates -> pd.v
  - plant.pelvis -> id.pelvis
  - plant.pelvis_rate -> id.pelvis_rate
  - plant.joints -> id.joints
  - plant.joint_rates -> id.joint_rates
  - pd.a_cmd -> id.joint_accelerations
  - plant.stance -> id.stance        # the foot the plant has welded
  - id.tau -> plant.tau
  - gait.pelvis -> plant.init.pelvis
  - gait.pelvis_rate -> plant.init.pelvis_rate
  - ik.joints -> plant.init.joints
  - ik.joint_rates -> plant.init.joint_rates

record:
  - ik.joints
  - plant.joints
  - plant.joint_rates
  - plant.pelvis
  - plant.pelvis_rate
  - plant.zmp
  - plant.ground
  - plant.weld.holds
  - plant.weld.cop_inside_sole
  - plant.weld.sole_margin
  - plant.left.stance
  - plant.right.stance
  - plant.constraint_residual
  - plant.quat_norm_error
  - plant.energy
  - plant.impact_velocity
  - gait.left.foot
  - gait.right.foot
  - plant.zmp.defined
  - id.zmp
  - id.zmp.defined
  - id.tau

output: humanoid_walk.csv
