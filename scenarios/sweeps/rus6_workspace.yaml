# rus6: peak actuator torque of the thesis trajectory (the 10 s quintic of ../rus6_tracking.yaml, the
# motion Appendix B of the thesis tabulates, rus6.md §8) for end positions drawn at random over the
# square |x|, |y| <= 0.2 m at the end height z = 0.25 m (16 samples, 10 s on two cores).
# Away from the centre (beyond about 0.17 m with the trajectory's end orientation) the platform
# leaves the workspace on the way: the plant's IDA then fails to converge (a leg at its stretched,
# singular pose) and the case is recorded as failed with that message; the sweep goes on.
#   mechsim sweep scenarios/sweeps/rus6_workspace.yaml --summary-csv rus6_workspace.csv
scenario: ../rus6_tracking.yaml
vary:
  - {set: traj.end.x, uniform: [-0.2, 0.2]}
  - {set: traj.end.y, uniform: [-0.2, 0.2]}
samples: 16
seed: 1
metrics:
  - {name: peak_torque, max_abs: id.tau}        # N.m, the largest of the six actuators
  - {name: rms_error, rms: error.position_error.norm}
keep: metrics
output: rus6_workspace.h5
