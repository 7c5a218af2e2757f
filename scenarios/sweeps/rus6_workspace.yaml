# rus6: the peak actuator torque the thesis trajectory needs (../rus6_thesis_torques.yaml: the 10 s
# quintic Appendix B of the thesis tabulates, rus6.md §8, and the inverse dynamics along it) for end
# positions drawn uniformly over the disc of radius 0.25 m around the axis at the end height
# z = 0.25 m (64 samples, about 8 s on two cores). Towards the rim the trajectory leaves the
# workspace on the way: the inverse kinematics finds a leg out of reach of its crank and rod, and the
# case is recorded as failed with that message, which names the leg (e.g. "leg 1: S_1 out of reach
# of crank+rod"); the sweep goes on. With seed 1, 44 of the 64 reach their end (every end position
# closer than 0.169 m to the axis, some as far as 0.244 m: the workspace is no disc), needing 10.5 to
# 33.1 N.m; of the 20 that fail, 14 fail at leg 3. `mechsim plot rus6_workspace.h5 --heatmap` draws
# the peak torque over the disc and the failed end positions as crosses (README.md shows it).
#   mechsim sweep scenarios/sweeps/rus6_workspace.yaml --summary-csv rus6_workspace.csv
scenario: ../rus6_thesis_torques.yaml
vary:
  - {set: [traj.end.x, traj.end.y], disc: [0, 0, 0.25]}  # uniform over the disc of radius 0.25 m
samples: 64
seed: 1
metrics:
  - {name: peak_torque, max_abs: id.tau}        # N.m, the largest of the six actuators
  - {name: rms_torque, rms: id.tau}             # N.m, the largest rms of the six
keep: metrics
output: rus6_workspace.h5
