# A vertical section of the Yokosuka scenario (yokosuka.yaml): west to east along local y = 127 m, through
# the two northern PLATEAU buildings and down the slope into the sea. A 2D case of the same data, for quick
# transect studies. 2D x = distance along the section from `from`; 2D y = height.
name: yokosuka_section
dimension: 2
dx: 0.5
duration: 5.0
crs: EPSG:6677
origin: [-8600, -82100]
section: {from: [-170, 127], to: [430, 127]}
solver:
  dt_max: 0.1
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
