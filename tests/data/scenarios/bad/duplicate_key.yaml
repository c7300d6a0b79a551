name: twice
dimension: 2
dx: 0.01
duration: 1
dx: 0.02
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
