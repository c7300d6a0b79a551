name: dry
dimension: 2
dx: 0.01
duration: 1
scene:
  - type: box
    min: [0, 0]
    max: [1, 1]
