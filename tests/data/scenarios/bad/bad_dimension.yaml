name: hyper
dimension: 4
dx: 0.01
duration: 1
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
