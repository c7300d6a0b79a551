name: relaxed
dimension: 2
dx: 0.01
duration: 1
solver:
  cfl: 0.2
  alpha: -0.1
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
