name: typo
dimension: 2
dx: 0.01
durration: 1
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
