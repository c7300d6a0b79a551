# no duration
name: forever
dimension: 2
dx: 0.01
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
