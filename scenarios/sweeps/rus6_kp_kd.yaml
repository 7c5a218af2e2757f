# rus6: peak actuator torque and tracking error over a kp x kd grid of the PD tracking scenario
# (../rus6_tracking.yaml, its first 2 s; the 16 cases take about 6 s on two cores). The task-space PD
# with feedforward gives the commanded acceleration, computed-torque inverse dynamics the six
# torques; kp in 1/s^2, kd in 1/s. The feedforward carries the motion, so the peak torque hardly
# moves (9.5267 to 9.5266 N.m), while the rms position error falls eightfold, from 1.2e-6 m
# (kp 100, kd 10) to 1.5e-7 m (kp 800, kd 70).
#   mechsim sweep scenarios/sweeps/rus6_kp_kd.yaml --summary-csv rus6_kp_kd.csv
scenario: ../rus6_tracking.yaml
stop: 2
vary:
  - {set: ctrl.kp, logspace: [100, 800, 4]}     # 100, 200, 400, 800
  - {set: ctrl.kd, linspace: [10, 70, 4]}       # 10, 30, 50, 70
metrics:
  - {name: peak_torque, max_abs: id.tau}        # N.m, the largest of the six actuators
  - {name: final_error, final: error.position_error.norm}
  - {name: rms_error, rms: error.position_error.norm}
keep: metrics
output: rus6_kp_kd.h5
