name: coarse
dimension: 2
dx: 0.5
duration: 1
scene:
  - type: box
    min: [0, 0]
    max: [2, 0.3]
    hollow: true
  - {type: water, min: [0, 0], max: [1, 0.2]}
