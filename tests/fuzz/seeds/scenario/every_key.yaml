# Every key of the scenario format once, in block and flow style.
experiment: {start: 0, stop: 0.01, step: 0.001, tolerance: 1e-8}
components:
  - name: src
    kind: fixture.source
  - name: g
    kind: fixture.gain
    parameter_set: thesis
    parameters:
      k: 2.5
      angle_deg: 30
      mode: fast
      on: true
      label: "a \"quoted\" text"
  - {name: lag, kind: fmu, file: models/lag_gain.fmu}
connections:
  - src.y1 -> g.in
  - g.out -> lag.u
record: [g.out, lag, src.pose]
output: results/every_key.csv
