# Validation (wave_maker): runup of a non-breaking solitary wave, H/d = 0.044, on a 1:19.85 beach, after
# Synolakis (1987) (tests/data/synolakis1987_solitary_runup_lab.csv: H/d = 0.044, R/d = 0.182, d = 37.97 cm).
# Still depth d = 0.38 m; a Goring piston at x = 0; flat bed to the toe at x = 2d = 0.76 m, then the beach
# y = (x − 0.76)/19.85 up to 1.4 d (x = 11.32 m); the still shoreline is at x = 0.76 + 19.85 d = 8.303 m.
# dx = 0.008 m = d/47.5 puts 2.1 particles in H (47 rows of water are seeded: the still level the gauges read is
# 0.376 m). The runup is the rise of the water's edge: R = (front_max − front_0)/19.85, `front` the leading edge
# of the water along x (the seeded still water ends at 8.064 m, 1.5Δx·19.85 short of the geometric shoreline).
# The solver settings hold the still beach still (README, "The shoreline"): the hydrostatic surface with a
# numerical viscosity between fluid particles, and the collisions for the runup tongue.
# Used by tests/validation/solitary_wave_test.cpp (the runup is disabled: see there; its still-water control runs).
# 35 000 particles, Δt = 7.7e-4 s, 18 282 steps to t = 14 s (12 min on one thread).
name: solitary_runup_2d
dimension: 2
dx: 0.008
duration: 14.0
solver:
  cfl: 0.2
  hydrostatic_surface: true
  numerical_viscosity: 1.5e-4
  collision_distance: 0.8
outputs:
  snapshot_interval: 0
  checkpoint_interval: 0
  gauge_interval: 0.01
  gauges:
    - {name: front, type: front, position: [0, 0], axis: x, direction: +1}
    - {name: offshore, type: water_level, position: [0.5, 0]}
scene:
  - {type: box, name: tank, min: [-0.1, 0], max: [11.32, 0.6], hollow: true, open_faces: [ymax]}
  - type: polygon
    name: beach
    vertices: [[0.2836, -0.024], [11.32, 0.532], [11.32, -0.024]]
  - {type: water, name: still_water, min: [0, 0], max: [11.32, 0.38]}
  - {type: wave_maker, name: piston, motion: solitary, height: 0.01672, depth: 0.38, position: [0, 0], size: [0, 0.6],
     direction: +x}
