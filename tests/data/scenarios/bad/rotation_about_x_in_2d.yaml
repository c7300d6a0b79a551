name: tilted
dimension: 2
dx: 0.01
duration: 1
scene:
  - type: water
    transform:
      rotation: [10, 0, 0]
    min: [0, 0]
    max: [1, 1]
