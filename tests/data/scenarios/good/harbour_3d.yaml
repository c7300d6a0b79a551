# A 3D wave tank with a rotated block (a building) on the shore.
name: harbour_3d
dimension: 3
dx: 0.02
duration: 2
gravity: [0, 0, -9.8]
solver:
  h_over_dx: 1.5
  smagorinsky: true
outputs:
  gauges:
    - {name: level_1, type: water_level, position: [1.0, 0.2, 0]}
scene:
  - type: box
    name: tank
    min: [0, 0, 0]
    max: [4, 0.6, 0.8]
    hollow: true
    open_faces: [zmax, xmax]
  - type: water
    name: reservoir
    min: [0, 0, 0]
    max: [1, 0.6, 0.4]
    velocity: [0.5, 0, 0]
  - type: box
    name: building
    transform: {translation: [3, 0.3, 0], rotation: [0, 0, 30]}
    min: [-0.1, -0.1, 0]
    max: [0.1, 0.1, 0.3]
