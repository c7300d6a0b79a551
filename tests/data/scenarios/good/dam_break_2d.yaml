# A 2D dam break onto a ramp, in a tank open at the top.
name: dam_break_2d
dimension: 2
dx: 0.01
duration: 1.5
fluid:
  density: 998.2
solver:
  kernel: cubic_spline
  cfl: 0.25
  shifting: false
outputs:
  snapshot_interval: 0.02
  gauges:
    - name: toe
      type: front
      position: [0, 0]
      axis: x
      direction: +1
    - {name: wall_pressure, type: pressure, position: [3.2, 0.05]}
scene:
  - type: group
    name: basin
    transform: {translation: [0.1, 0]}
    children:
      - type: box
        name: tank
        min: [0, 0]
        max: [3.2, 1.0]
        hollow: true
        open_faces: [ymax]
        children:
          - type: water
            name: column
            min: [0, 0]
            max: [0.6, 0.5]
      - type: polygon
        name: ramp
        transform: {translation: [2.0, 0], rotation: 0}
        vertices: [[0, 0], [1.2, 0], [1.2, 0.3]]
