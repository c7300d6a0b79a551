name: probes
dimension: 2
dx: 0.01
duration: 1
outputs:
  gauges:
    - {name: p1, type: pressure, position: [0.5, 0.1]}
    - {name: p2, type: presure, position: [0.5, 0.2]}
scene:
  - {type: water, min: [0, 0], max: [1, 1]}
