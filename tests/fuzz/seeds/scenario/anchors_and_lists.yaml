experiment:
  start: 0.5
  stop: 1.5
  step: &h 0.25
components:
  - &gain {name: a, kind: fixture.gain, parameters: {k: -1e-3}}
  - {name: b, kind: fixture.gain, parameters: {k: *h}}
connections: [a.out -> b.in]
record:
  - a
