name: inverted
dimension: 2
dx: 0.01
duration: 1
scene:
  - type: water
    min: [0, 0.5]
    max: [1, 0.2]
