name: typo
dimension: 2
dx: 0.01
duration: 1
solver:
  kernel: wendland_c2
  clf: 0.3
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
