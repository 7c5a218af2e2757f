# Two rus6 tracking loops side by side: rus6_tracking.yaml twice (a_* and b_*), identical and
# sharing nothing. Two equal closed loops are the case where a second thread should nearly halve
# the run time: the master steps each loop, with its exchange, on its own thread (host/README.md,
# "Threads"). The two loops' results are equal, and equal bit for bit on one and on two threads
# (tests/host/rus6_loops_test.cpp); tests/bench/scenarios measures the speed-up.
experiment:
  start: 0
  stop: 10
  step: 0.001
  tolerance: 1e-8

components:
  - name: a_traj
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
  - name: a_ctrl
    kind: controller.pd6
    parameters:
      kp: 400
      kd: 40
  - name: a_id
    kind: rus6.inverse_dynamics
    parameter_set: default
  - name: a_plant
    kind: rus6.plant
    parameter_set: default
    parameters:
      start.z: 0.3
  - name: a_error
    kind: tracking.pose_error

  - name: b_traj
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
  - name: b_ctrl
    kind: controller.pd6
    parameters:
      kp: 400
      kd: 40
  - name: b_id
    kind: rus6.inverse_dynamics
    parameter_set: default
  - name: b_plant
    kind: rus6.plant
    parameter_set: default
    parameters:
      start.z: 0.3
  - name: b_error
    kind: tracking.pose_error

connections:
  - a_traj.position -> a_ctrl.x_d
  - a_traj.velocity -> a_ctrl.v_d
  - a_traj.acceleration -> a_ctrl.a_d
  - a_plant.pose -> a_ctrl.x
  - a_plant.velocity -> a_ctrl.v
  - a_plant.pose -> a_id.pose
  - a_plant.velocity -> a_id.velocity
  - a_ctrl.a_cmd -> a_id.acceleration
  - a_id.tau -> a_plant.tau
  - a_traj.position -> a_error.desired
  - a_plant.pose -> a_error.measured
  - b_traj.position -> b_ctrl.x_d
  - b_traj.velocity -> b_ctrl.v_d
  - b_traj.acceleration -> b_ctrl.a_d
  - b_plant.pose -> b_ctrl.x
  - b_plant.velocity -> b_ctrl.v
  - b_plant.pose -> b_id.pose
  - b_plant.velocity -> b_id.velocity
  - b_ctrl.a_cmd -> b_id.acceleration
  - b_id.tau -> b_plant.tau
  - b_traj.position -> b_error.desired
  - b_plant.pose -> b_error.measured

record:
  - a_error.position_error.norm
  - a_error.orientation_error.angle
  - a_id.tau
  - a_plant.constraint_residual
  - b_error.position_error.norm
  - b_error.orientation_error.angle
  - b_id.tau
  - b_plant.constraint_residual

output: two_rus6_tracking.csv
