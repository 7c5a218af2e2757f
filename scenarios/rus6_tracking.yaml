# rus6 closed-loop tracking of the RUS thesis trajectory (rus6.md §4.4): the 10 s quintic
# from (0, 0, 0.3) m, beta = 0 to (0.07, 0.15, 0.25) m, beta = (15, 30, 5) deg; a task-space PD with
# feedforward (kp = 400 1/s2, kd = 40 1/s) on x, y, z and the Z-Y-Z angles gives the commanded
# platform acceleration; rus6.inverse_dynamics turns the measured pose and rates with that
# acceleration into the six actuator torques (computed torque), held over each 1 ms step by
# rus6.plant, the forward-dynamics DAE integrated by IDA. The plant's pose and rates are fed back.
# tracking.pose_error compares the trajectory with the plant's pose (position error, rotation vector
# of R_d R_m^T); tests/validation/rus6 runs it and checks its outputs (< 1e-4 m, < 1e-3 rad).
# `mechsim plot rus6_tracking.csv --scenario scenarios/rus6_tracking.yaml` draws a figure per port:
# the torques (id.tau), the poses (traj.position, plant.pose) and the errors (error.position_error, ...).
experiment:
  start: 0
  stop: 10
  step: 0.001
  tolerance: 1e-8

components:
  - name: traj
    kind: trajectory.quintic
    parameters:
      start.z: 0.3
      end.x: 0.07
      end.y: 0.15
      end.z: 0.25
      end.alpha_deg: 15
      end.beta_deg: 30
      end.gamma_deg: 5
      duration: 10
  - name: ctrl
    kind: controller.pd6
    parameters:
      kp: 400
      kd: 40
  - name: id
    kind: rus6.inverse_dynamics
    parameter_set: default
  - name: plant
    kind: rus6.plant
    parameter_set: default
    parameters:
      start.z: 0.3
  - name: error
    kind: tracking.pose_error

connections:
  - traj.position -> ctrl.x_d
  - traj.velocity -> ctrl.v_d
  - traj.acceleration -> ctrl.a_d
  - plant.pose -> ctrl.x
  - plant.velocity -> ctrl.v
  - plant.pose -> id.pose
  - plant.velocity -> id.velocity
  - ctrl.a_cmd -> id.acceleration
  - id.tau -> plant.tau
  - traj.position -> error.desired
  - plant.pose -> error.measured

record:
  - traj.position
  - plant.pose
  - id.tau
  - error.position_error
  - error.position_error.norm
  - error.orientation_error
  - error.orientation_error.angle
  - plant.constraint_residual
  - plant.energy
  - plant.residual.norm
  - plant.leg1.F9_w.x               # S-joint force of leg 1 in the plant (lambda) ...
  - plant.leg1.F9_w.y
  - plant.leg1.F9_w.z
  - id.leg1.F9_w.x                  # ... and from inverse dynamics
  - id.leg1.F9_w.y
  - id.leg1.F9_w.z
  - plant.leg1.branch
  - plant.leg2.branch
  - plant.leg3.branch
  - plant.leg4.branch
  - plant.leg5.branch
  - plant.leg6.branch

output: rus6_tracking.csv
