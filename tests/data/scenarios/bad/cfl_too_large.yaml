name: unstable
dimension: 2
dx: 0.01
duration: 1
solver:
  cfl: 1.5
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
