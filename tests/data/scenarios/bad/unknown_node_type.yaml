name: typo
dimension: 2
dx: 0.01
duration: 1
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
  - type: bx
    min: [2, 0]
    max: [3, 1]
