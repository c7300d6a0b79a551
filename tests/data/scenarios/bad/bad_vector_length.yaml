name: flatland
dimension: 2
dx: 0.01
duration: 1
gravity: [0, -9.81, 0]
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
