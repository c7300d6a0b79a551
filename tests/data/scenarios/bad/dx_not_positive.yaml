name: zero_dx
dimension: 2
dx: 0
duration: 1
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
