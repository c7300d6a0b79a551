name: wrong_type
dimension: 2
dx: abc
duration: 1
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
