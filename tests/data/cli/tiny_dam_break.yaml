# A tiny 2D dam break for the command-line tests: a 0.2 x 0.4 m column in a 0.8 x 0.6 m tank, 0.05 s.
name: tiny_dam_break
dimension: 2
dx: 0.02
duration: 0.05
outputs:
  snapshot_interval: 0.01
  checkpoint_interval: 4
  gauges:
    - {name: toe, type: front, position: [0, 0], axis: x, direction: +1}
    - {name: column_height, type: water_level, position: [0.05, 0]}
    - {name: wall_pressure, type: pressure, position: [0.01, 0.03]}
scene:
  - type: box
    name: tank
    min: [0, 0]
    max: [0.8, 0.6]
    hollow: true
    open_faces: [ymax]
    children:
      - {type: water, name: column, min: [0, 0], max: [0.2, 0.4]}
