# The 2D section of yokosuka.yaml along local y = 127 m (yokosuka_section.yaml) with the 3D scenario's bore: a
# 6 m high body of water over x >= 300 m moving west at 4 m/s, released at t = 0, run up the sloping sea bed to
# the shore and the buildings. At dx = 0.5 m this flow needs the collision of close fluid pairs
# (solver.collision_distance): without it the run diverges at t = 7.4 s (README here). 12 s: about 20 s on 2 cores.
name: yokosuka_section_bore
dimension: 2
dx: 0.5
duration: 12.0
crs: EPSG:6677
origin: [-8600, -82100]
section: {from: [-170, 127], to: [430, 127]}
solver:
  dt_max: 0.1
  collision_distance: 0.8
outputs:
  snapshot_interval: 0.5
scene:
  - type: domain
    name: transect
    min: [0, -10]
    max: [600, 26]
  - type: terrain
    name: coast
    source: slope
    elevation: 3.5
    at: [0, 0]
    gradient: [-0.02, 0]
  - type: buildings
    name: plateau
    file: data/52397519_bldg_6697_op.gml
    layer: Building
    height: {rule: solid}
    id_attribute: gml_id
  - type: sea
    name: bay
    level: 0.0
    region: {min: [175, -200], max: [430, 200]}
  - type: bore
    name: tsunami
    level: 6.0
    region: {min: [300, -200], max: [430, 200]}
    velocity: [-4.0, 0]
