name: deep
dimension: 2
dx: 0.01
duration: 1
scene:
  - type: group
    name: site
    children:
      - {type: water, min: [0, 0], max: [1, 1]}
      - type: box
        name: wall
        min: [2, 0]
        max: [3, 1]
        hollw: true
