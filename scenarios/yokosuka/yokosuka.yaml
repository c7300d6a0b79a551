# Kannonzaki, Yokosuka (Kanagawa): the 13 PLATEAU buildings of tile 52397519 (Yokosuka Museum of Art and its
# neighbours) on an analytic coastal slope, the sea to the east. See README.md here for what is real and what
# is assumed. Build: `inundate build scenarios/yokosuka/yokosuka.yaml`; finer: `--set dx=1`.
name: yokosuka
dimension: 3
dx: 2.0
duration: 12.0
crs: EPSG:6677                # JGD2011 / Japan Plane Rectangular CS IX (Kanagawa)
origin: [-8600, -82100]       # easting, northing of the local origin (m)
solver:
  h_over_dx: 1.3
  dt_max: 0.1               # the CFL limit decides (the default 0.01 s is for laboratory scales)
outputs:
  snapshot_interval: 1.0
  surface_meshes: true
  checkpoint_interval: 100
  transects:                # water level every 10 m along the line y = 0, from the city to the open sea
    - {name: shore_profile, from: [100, 0, 0], to: [400, 0, 0], points: 31}
scene:
  - type: domain
    name: site
    min: [-170, -200, -10]
    max: [430, 200, 26]
    walls: [xmin, xmax, ymin, ymax, zmin]
  # PLATEAU's terrain tile in data/ covers another part of Yokosuka, so the ground is an analytic slope:
  # 3.5 m at the local origin, falling 1:50 towards the sea in the east: the shore (z = 0) at x = 175, just
  # east of the museum's easternmost building, and 5 m of water at the domain's east end.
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
    height: {rule: solid}     # lod1Solid as they are (lod1Solid of the parts for the one made of BuildingParts)
    id_attribute: gml_id
  - type: sea
    name: bay
    level: 0.0
    region: {min: [175, -200], max: [430, 200]}
  # The tsunami, as a bore: a 6 m high body of water over the eastern 130 m of the domain, released at t = 0,
  # moving west at 4 m/s; it reaches the shore (x = 175) in about 10 s.
  - type: bore
    name: tsunami
    level: 6.0
    region: {min: [300, -200], max: [430, 200]}
    velocity: [-4.0, 0, 0]
  # Four cars (4.5 × 1.8 × 1.5 m, 1200 kg) parked beside the buildings by the shore, each 0.3 m above the
  # ground under it (they settle in the first second). At dx = 2 m a car is smaller than a particle spacing, so
  # it is a sub-resolution body (coupling: auto → drag): moved by the drag and buoyancy of the flow around it,
  # colliding with the ground, the buildings and each other (ETI); tracks in debris_tracks.geojson.
  - {type: debris, name: car_1, min: [160.0, -150.0, 0.58], max: [161.8, -145.5, 2.08], mass: 1200}
  - {type: debris, name: car_2, min: [160.0, -163.0, 0.58], max: [161.8, -158.5, 2.08], mass: 1200}
  - {type: debris, name: car_3, min: [160.0, -176.0, 0.58], max: [161.8, -171.5, 2.08], mass: 1200}
  - {type: debris, name: car_4, min: [137.0, -163.0, 1.04], max: [138.8, -158.5, 2.54], mass: 1200}
  - type: gauge
    name: museum_front
    kind: water_level
    position: [170, 0, 0]
