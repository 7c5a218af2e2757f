# humanoid: the smallest ZMP margin over a step length x step period grid of the balanced R1 gait
# (../humanoid_walk.yaml: its first second tracked in closed loop). gait.l_s is the stride length and
# gait.step_time the step duration (parameters of the component named gait), which the plant's
# support exchange (plant.contact.step_time) must follow: the two go together, so the grid is a
# cases file (humanoid_step.csv) that sets both. The balanced sway is searched for each pair. The
# plant's weld.sole_margin is the distance of the ZMP (the stance foot's centre of pressure) from the
# sole's nearest edge, negative outside, so `min` is the smallest margin of the run; the x range of
# the ZMP shows how far it travelled. 3 x 3 cases of 1 s each, about 5 s on two cores; a pair the gait
# cannot plan (step_time 0.4 s) is a failed case with the component's message. Of the others only
# l_s = 0.3 m keeps the ZMP inside throughout: by 0.15 mm with 0.5 s steps and by 26 mm with 0.6 s;
# with 0.2 or 0.4 m strides the biped falls (margins of -2 to -3 m).
#   mechsim sweep scenarios/sweeps/humanoid_step.yaml --summary-csv humanoid_step.csv
scenario: ../humanoid_walk.yaml
vary:
  - {cases: humanoid_step.csv}   # l_s in {0.2, 0.3, 0.4} m x step_time in {0.4, 0.5, 0.6} s
metrics:
  - {name: zmp_margin, min: plant.weld.sole_margin}   # m, the smallest over the run; < 0: outside
  - {name: zmp_x_max, max: plant.zmp.x}
  - {name: zmp_x_min, min: plant.zmp.x}
keep: metrics
output: humanoid_step.h5
