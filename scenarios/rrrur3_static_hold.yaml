# rrrur3: the platform held at the thesis mid-path pose (t = 2.5 s: p = (0, 0, 195) mm,
# (phi, theta, psi) = (0, 5, 20) deg) under the thesis's external load. The desired motion is at
# rest, so rrrur3.inverse_dynamics' feedforward is the statics (78x78) torque; a weak task-space PD
# is needed because a held configuration is open-loop unstable (rrrur3.md §8.6). If statics and forward
# dynamics agree, the platform stays within 1e-8 m over 2 s and the PD correction stays below 1e-6
# of the static torque (tests/validation/rrrur3/scenario_test.cpp).
experiment:
  start: 0
  stop: 2
  step: 0.001
  tolerance: 1e-8

components:
  - name: id
    kind: rrrur3.inverse_dynamics
    parameters:
      kp: 100                 # 1/s2
      kd: 20                  # 1/s
      pose.x: 0.0
      pose.y: 0.0
      pose.z: 0.195
      pose.alpha_deg: 0
      pose.beta_deg: 5
      pose.gamma_deg: 20
      fe.fz: 2
      fe.mz: 0.5
  - name: plant
    kind: rrrur3.plant
    parameters:
      initial.x: 0.0
      initial.y: 0.0
      initial.z: 0.195
      initial.alpha_deg: 0
      initial.beta_deg: 5
      initial.gamma_deg: 20
      fe.fz: 2
      fe.mz: 0.5

connections:
  - plant.position -> id.measured_position
  - plant.orientation -> id.measured_orientation
  - plant.velocity -> id.measured_velocity
  - plant.angular_velocity -> id.measured_angular_velocity
  - id.torque -> plant.torque

record:
  - id.tracking_error.position
  - id.tracking_error.orientation
  - id.torque
  - id.feedforward_torque
  - plant.constraint_residual

output: rrrur3_static_hold.csv
