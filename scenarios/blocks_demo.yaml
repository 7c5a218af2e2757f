# Blocks-only demo: a 10 s quintic (10-15-6) pose trajectory drives a 6-channel PD controller with
# feedforward. No plant is in the loop yet (the rus6 tracking demo replaces this one), so the
# measured pose is held at the start pose and the command shows what a tracking controller would ask
# for: a_cmd = a_d + kd (v_d - v) + kp (x_d - x).
experiment:
  start: 0
  stop: 10
  step: 0.01

components:
  - name: traj
    kind: trajectory.quintic
    parameters:
      start.z: 0.50
      end.x: 0.10
      end.y: 0.05
      end.z: 0.55
      end.alpha_deg: 20
      end.beta_deg: 10
      end.gamma_deg: -15
      start_time: 0
      duration: 10
  - name: pd
    kind: controller.pd6
    parameters:
      kp: 100
      kd: 20
      x[3]: 0.50          # measured pose held at the start pose (input start value)

connections:
  - traj.position -> pd.x_d
  - traj.velocity -> pd.v_d
  - traj.acceleration -> pd.a_d

record:
  - traj.position
  - traj.velocity
  - traj.acceleration
  - pd.a_cmd

output: blocks_demo.csv
