# The humanoid thesis case (seeds/000, Ch. 5) in thesis mode: the planar R1/A1 gait (two steps of
# 0.5 s, right leg swinging first) through the closed-form leg IK into open-loop inverse dynamics
# with 1 N on each stance foot and the base rows ignored. `mechsim plot` draws what the seed lacks:
#   humanoid_thesis_id_N.m.png          Figs. 5.0.1-5.0.8: hip, knee, ankle and toe torques
#   humanoid_thesis_ik_rad*.png         Apps. A-C: theta_32, theta_76, theta_98 of both legs, their
#                                       rates and accelerations
#   humanoid_thesis_id_m.png            where the ZMP of the planar gait goes (physical mode, reported
#                                       only: it lies beside the stance foot, the gait does not sway)
experiment:
  start: 0
  stop: 1
  step: 0.005

components:
  - name: gait
    kind: trajectory.gait
  - name: ik
    kind: humanoid.ik
  - name: id
    kind: humanoid.inverse_dynamics
    parameter_set: thesis

connections:
  - gait.pelvis -> ik.pelvis
  - gait.pelvis_rate -> ik.pelvis_rate
  - gait.pelvis_acc -> ik.pelvis_acc
  - gait.left.foot -> ik.left.foot
  - gait.left.foot_rate -> ik.left.foot_rate
  - gait.left.foot_acc -> ik.left.foot_acc
  - gait.right.foot -> ik.right.foot
  - gait.right.foot_rate -> ik.right.foot_rate
  - gait.right.foot_acc -> ik.right.foot_acc
  - gait.pelvis -> id.pelvis
  - gait.pelvis_rate -> id.pelvis_rate
  - gait.pelvis_acc -> id.pelvis_acc
  - ik.joints -> id.joints
  - ik.joint_rates -> id.joint_rates
  - ik.joint_accelerations -> id.joint_accelerations
  - gait.stance -> id.stance

record:
  - id.left.hip_pitch.tau
  - id.right.hip_pitch.tau
  - id.left.knee.tau
  - id.right.knee.tau
  - id.left.ankle_pitch.tau
  - id.right.ankle_pitch.tau
  - id.left.toe.tau
  - id.right.toe.tau
  - id.left.hip_roll.tau
  - id.right.hip_roll.tau
  - id.left.ankle_roll.tau
  - id.right.ankle_roll.tau
  - id.left.ankle_yaw.tau
  - id.right.ankle_yaw.tau
  - ik.left.hip_pitch
  - ik.left.knee
  - ik.left.ankle_pitch
  - ik.right.hip_pitch
  - ik.right.knee
  - ik.right.ankle_pitch
  - ik.left.hip_pitch.dot
  - ik.left.knee.dot
  - ik.left.ankle_pitch.dot
  - ik.right.hip_pitch.dot
  - ik.right.knee.dot
  - ik.right.ankle_pitch.dot
  - ik.left.hip_pitch.ddot
  - ik.left.knee.ddot
  - ik.left.ankle_pitch.ddot
  - ik.right.hip_pitch.ddot
  - ik.right.knee.ddot
  - ik.right.ankle_pitch.ddot
  - id.zmp
  - gait.left.stance
  - gait.right.stance

output: humanoid_thesis.csv
