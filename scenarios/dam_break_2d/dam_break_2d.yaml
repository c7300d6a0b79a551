# 2D dam break after Martin & Moyce (1952): a water column of width a = 0.1 m and height 2a (n² = 2)
# released at t = 0 against the left wall of a tank 6a long. Compare the `front` gauge as Z = x/a against
# T = t·sqrt(2g/a) with tests/data/martin_moyce_1952_dambreak.csv (block MM_T2). T = 3.4 at t = 0.245 s.
# Coarser or finer: `inundate run dam_break_2d.yaml --set dx=0.0025`.
name: dam_break_2d
dimension: 2
dx: 0.005            # a/20
duration: 0.245
fluid:
  density: 1000.0
  kinematic_viscosity: 1.0e-6
solver:
  kernel: wendland_c2
  h_over_dx: 1.3
  cfl: 0.2
  alpha: 0.01
outputs:
  snapshot_interval: 0.01
  checkpoint_interval: 100
  gauges:
    - {name: front, type: front, position: [0, 0], axis: x, direction: +1}
    - {name: level_at_wall, type: water_level, position: [0.0025, 0]}
    - {name: p_wall_base, type: pressure, position: [0.0, 0.01]}
scene:
  - type: box
    name: tank
    min: [0, 0]
    max: [0.6, 0.3]
    hollow: true
    open_faces: [ymax]
  - type: water
    name: column
    min: [0, 0]
    max: [0.1, 0.2]
