# Computed-torque hold: IK of a fixed slider target, inverse dynamics of that (static) joint state,
# and the plant driven by the resulting crank torque. The torque balances gravity exactly, so the
# plant, started at rest at the same slider position, stays there.
experiment:
  start: 0
  stop: 1
  step: 0.01

components:
  - name: ik
    kind: slider_crank.ik
    parameters:
      target.x: 0.3
  - name: id
    kind: slider_crank.inverse_dynamics
  - name: plant
    kind: slider_crank.plant
    parameters:
      initial.x: 0.3

connections:
  - ik.q -> id.q
  - ik.v -> id.v
  - ik.a -> id.a
  - id.effort -> plant.effort

record:
  - plant.q
  - id.effort

output: slider_crank_hold.csv
