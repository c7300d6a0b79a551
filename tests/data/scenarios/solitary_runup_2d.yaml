# Validation (wave_maker): runup of a non-breaking solitary wave, H/d = 0.0185 (the NTHMP benchmark problem 4's
# non-breaking case), on a 1:19.85 beach, after Synolakis (1987) (tests/data/synolakis1987_solitary_runup_lab.csv:
# its rows at H/d = 0.018 and 0.019 give R/d = 0.0757 on average). Still depth d = 0.38 m; a Goring piston at x = 0;
# flat bed to the toe at x = 2d = 0.76 m, then the beach y = (x − 0.76)/19.85 up to 1.4 d (x = 11.32 m); the still
# shoreline is at x = 0.76 + 19.85 d = 8.303 m.
# dx = 0.0057 m = d/67 puts 1.2 particles in H (the seeded still level the gauges read is 0.3819 m). The runup is the
# rise of the water's edge: R = (front_max − front_0)/19.85, `front` the leading edge of the water along x (the
# seeded still water ends at 8.2251 m, 0.69Δx·19.85 short of the geometric shoreline).
# The solver settings hold the still beach still and stop the runup tongue where it stops (README, "The
# shoreline"): the hydrostatic surface, the thin-layer films on the beach (thin_layers), a numerical viscosity
# between fluid particles scaled as Δx^1.5 (1.5e-4 m²/s at Δx = 0.008 m), and the collisions of close pairs.
# Used by tests/validation/solitary_wave_test.cpp: the runup and its still-water control (H = 1 µm), both disabled (the
# runup, by the front gauge before 2026-12-24, is 3% under the measurement here, 28% over it at d/95; with
# solver.wall_friction: log_law 22% under here, 5% over at d/95), the runup at H/d = 0.044 with bed friction (runs) and the control
# without thin_layers at d/47.5 (runs), the last three through overrides of this file.
# 68 662 particles, Δt = 5.4e-4 s, 29 553 steps to t = 16 s (about 40 min on one thread).
name: solitary_runup_2d
dimension: 2
dx: 0.0057
duration: 16.0
solver:
  cfl: 0.2
  hydrostatic_surface: true
  numerical_viscosity: 9.0e-5
  thin_layers: true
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
  - {type: wave_maker, name: piston, motion: solitary, height: 0.00703, depth: 0.38, position: [0, 0], size: [0, 0.6],
     direction: +x}
