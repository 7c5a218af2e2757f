# humanoid: does the ZMP stay inside the stance sole over a step length x step period grid of the
# balanced R1 gait (../humanoid_walk.yaml: its first second tracked in closed loop)? gait.l_s is the
# stride length and gait.step_time the step duration (parameters of the component named gait), which
# the plant's support exchange (plant.contact.step_time) must follow: the two go together, so the
# grid is a cases file (humanoid_step.csv) that sets both. The balanced sway is searched for each
# pair. The plant reports whether the ZMP of the weld force lies in the sole rectangle
# (weld.cop_inside_sole, 0 or 1), so `min` is 1 when it held throughout and 0 otherwise; the x range
# of the plant's ZMP shows how far it travelled. (A signed distance of the ZMP from the sole's edges
# is not an output of the plant, so the smallest margin itself cannot be a metric yet.) 3 x 3 cases
# of 1 s each, about 20 s on two cores; a pair the gait cannot plan (step_time 0.4 s) is a failed
# case with the component's message. Of the others only l_s = 0.3 m keeps the ZMP inside throughout.
#   mechsim sweep scenarios/sweeps/humanoid_step.yaml --summary-csv humanoid_step.csv
scenario: ../humanoid_walk.yaml
vary:
  - {cases: humanoid_step.csv}   # l_s in {0.2, 0.3, 0.4} m x step_time in {0.4, 0.5, 0.6} s
metrics:
  - {name: zmp_inside, min: plant.weld.cop_inside_sole}
  - {name: zmp_x_max, max: plant.zmp.x}
  - {name: zmp_x_min, min: plant.zmp.x}
keep: metrics
output: humanoid_step.h5
