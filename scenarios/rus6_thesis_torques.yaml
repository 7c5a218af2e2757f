# rus6: the actuator torques the thesis trajectory needs (rus6.md §8, the motion Appendix B of the
# thesis tabulates): a quintic from the home pose (0, 0, 0.3) m to (0.07, 0.15, 0.25) m with the Z-Y-Z
# angles (15, 30, 5)° in 10 s, and the inverse dynamics of the six legs along it. No plant: the
# torques are those of the desired motion, as the thesis computes them. A pose out of reach fails the
# run with the inverse kinematics' message naming the leg (scenarios/sweeps/rus6_workspace.yaml
# varies the end position over the workspace).
#   mechsim run scenarios/rus6_thesis_torques.yaml -o rus6_thesis_torques.csv
experiment:
  start: 0
  stop: 10
  step: 0.001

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
  - name: id
    kind: rus6.inverse_dynamics
    parameter_set: default

connections:
  - traj.position -> id.pose
  - traj.velocity -> id.velocity
  - traj.acceleration -> id.acceleration

record:
  - traj.position
  - id.tau
