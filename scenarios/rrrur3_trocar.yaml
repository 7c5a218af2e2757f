# rrrur3: the thesis trocar motion (docs/mechanisms/rrrur3.md §9) tracked in closed loop.
# The trajectory block gives the desired platform pose, velocity and acceleration (Z-Y-Z angles
# alpha, beta, gamma = phi, theta, psi); rrrur3.inverse_dynamics turns them into torques with a
# task-space PD on the measured platform (computed torque: commanded acceleration
# A_d + kd (V_d - V) + kp e); the plant integrates the forward-dynamics DAE under the thesis's
# external load F_e = (0, 0, 2 N, 0, 0, 0.5 N.m) in the platform frame. Expected: tracking errors
# below 1e-4 m and 1e-3 rad (tests/validation/rrrur3/scenario_test.cpp).
experiment:
  start: 0
  stop: 5
  step: 0.001
  tolerance: 1e-8

components:
  - name: traj
    kind: trajectory.quintic
    parameters:
      start.x: 0.070
      start.y: 0.070
      start.z: 0.140
      start.alpha_deg: 0      # phi
      start.beta_deg: 25      # theta
      start.gamma_deg: 15     # psi  (anguloI = (psi, theta, phi) = (15, 25, 0) deg)
      end.x: -0.070
      end.y: -0.070
      end.z: 0.250
      end.alpha_deg: 0
      end.beta_deg: -15
      end.gamma_deg: 25       # anguloF = (25, -15, 0) deg
      duration: 5
  - name: id
    kind: rrrur3.inverse_dynamics
    parameter_set: default
    parameters:
      kp: 400                 # 1/s2: natural frequency 20 rad/s, critically damped
      kd: 40                  # 1/s
      fe.fz: 2
      fe.mz: 0.5
  - name: plant
    kind: rrrur3.plant
    parameter_set: default
    parameters:
      initial.x: 0.070
      initial.y: 0.070
      initial.z: 0.140
      initial.alpha_deg: 0
      initial.beta_deg: 25
      initial.gamma_deg: 15
      fe.fz: 2
      fe.mz: 0.5

connections:
  - traj.position -> id.pose
  - traj.velocity -> id.velocity
  - traj.acceleration -> id.acceleration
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
  - plant.position
  - plant.orientation
  - plant.constraint_residual
  - plant.energy

output: rrrur3_trocar.csv
