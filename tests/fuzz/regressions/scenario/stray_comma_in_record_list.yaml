# ]The humanoid thesis case (seehumanoid_thesis_ik_rad*.png         Apps. A-C: theta_32, theta_76, theta_98 of both legs, their
#                              record:         rates and accelerations
#   humanoid_thesis_id_m.png          JJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJJ  where the ZMP of the planar gait gch.dot
  - ik.left.hip_pitch.ddot
  - ik.left.knee.deot
  - ik.left.ankle_pitch.ddot
  - ik.right.hip_pitch.ddot
  - ik.right.knee.ddot
  - ik.right.ankle_pitch.ddot
  - id.zmp
  - gait.left.stance
  , gait.right.stance

output: humanoid_thesis.csv
