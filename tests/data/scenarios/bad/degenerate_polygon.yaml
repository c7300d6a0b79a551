name: needle
dimension: 2
dx: 0.01
duration: 1
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
  - type: polygon
    vertices: [[0, 0], [1, 1], [2, 2]]
