# Two mechanisms in one scenario: the rus6 tracking loop (rus6_tracking.yaml) and the rrrur3 trocar
# loop (rrrur3_trocar.yaml) side by side for the 5 s of the trocar motion. The loops share nothing,
# so the master steps them in parallel on its worker threads (--threads), with results identical
# bit for bit to a one-thread run.
experiment:
  start: 0
  stop: 5
  step: 0.001
  tolerance: 1e-8

components:
  - name: rus6_traj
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
  - name: rus6_ctrl
    kind: controller.pd6
    parameters:
      kp: 400
      kd: 40
  - name: rus6_id
    kind: rus6.inverse_dynamics
    parameter_set: default
  - name: rus6_plant
    kind: rus6.plant
    parameter_set: default
    parameters:
      start.z: 0.3
  - name: rus6_error
    kind: tracking.pose_error

  - name: rrrur3_traj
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
  - name: rrrur3_id
    kind: rrrur3.inverse_dynamics
    parameter_set: default
    parameters:
      kp: 400                 # 1/s2: natural frequency 20 rad/s, critically damped
      kd: 40                  # 1/s
      fe.fz: 2
      fe.mz: 0.5
  - name: rrrur3_plant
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
  - rus6_traj.position -> rus6_ctrl.x_d
  - rus6_traj.velocity -> rus6_ctrl.v_d
  - rus6_traj.acceleration -> rus6_ctrl.a_d
  - rus6_plant.pose -> rus6_ctrl.x
  - rus6_plant.velocity -> rus6_ctrl.v
  - rus6_plant.pose -> rus6_id.pose
  - rus6_plant.velocity -> rus6_id.velocity
  - rus6_ctrl.a_cmd -> rus6_id.acceleration
  - rus6_id.tau -> rus6_plant.tau
  - rus6_traj.position -> rus6_error.desired
  - rus6_plant.pose -> rus6_error.measured
  - rrrur3_traj.position -> rrrur3_id.pose
  - rrrur3_traj.velocity -> rrrur3_id.velocity
  - rrrur3_traj.acceleration -> rrrur3_id.acceleration
  - rrrur3_plant.position -> rrrur3_id.measured_position
  - rrrur3_plant.orientation -> rrrur3_id.measured_orientation
  - rrrur3_plant.velocity -> rrrur3_id.measured_velocity
  - rrrur3_plant.angular_velocity -> rrrur3_id.measured_angular_velocity
  - rrrur3_id.torque -> rrrur3_plant.torque


record:
  - rus6_error.position_error.norm
  - rus6_error.orientation_error.angle
  - rus6_id.tau
  - rrrur3_id.tracking_error.position
  - rrrur3_id.tracking_error.orientation
  - rrrur3_id.torque

output: two_mechanisms.csv
