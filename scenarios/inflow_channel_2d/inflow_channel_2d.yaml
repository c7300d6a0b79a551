# A steady open-channel flow (2D): water 0.2 m deep flowing at 0.5 m/s (Froude number 0.36) enters a 4 m flat
# channel through an inflow boundary at x = 0 and leaves through an outflow boundary at x = 4 m. The depth and
# the discharge (0.1 m²/s) must hold along the channel. See README.md.
# Other flows: `--set scene.upstream.velocity=1.0 --set scene.upstream.level=0.3 --set scene.downstream.level=0.3`
# (and the water block to match).
name: inflow_channel_2d
dimension: 2
dx: 0.02              # 10 particles over the depth
duration: 8.0            # the water passes the channel once
outputs:
  snapshot_interval: 0.1
  checkpoint_interval: 500
  gauges:
    - {name: depth_1m, type: depth, position: [1.0, 0]}
    - {name: depth_2m, type: depth, position: [2.0, 0]}
    - {name: depth_3m, type: depth, position: [3.0, 0]}
    - {name: u_2m, type: velocity, position: [2.0, 0.1]}
  transects:
    - {name: surface, from: [0.2, 0], to: [3.8, 0], points: 19}   # the water level every 0.2 m
scene:
  - {type: domain, name: channel, min: [0, 0], max: [4, 0.6], walls: [ymin]}   # a bed, open ends, open top
  - {type: water, name: flow, min: [0, 0], max: [4, 0.2], velocity: [0.5, 0]}   # the steady state at t = 0
  - {type: inflow, name: upstream, face: xmin, level: 0.2, velocity: 0.5}
  - {type: outflow, name: downstream, face: xmax, level: 0.2}   # the tailwater level (subcritical flow)
