# Hilo harbour (Hawaii): the NTHMP 2015 benchmark DEM (1/3 arc-second, ~10 m) as terrain and bathymetry,
# the sea at its still level, no buildings. See README.md here for the CRS this file assigns and why.
# Build: `inundate build scenarios/hilo/hilo.yaml`.
name: hilo
dimension: 3
dx: 10.0
duration: 10.0
crs: EPSG:32605               # WGS 84 / UTM zone 5N (metres)
origin: [283394.4, 2184251.6] # the DEM's centre, lon -155.067, lat 19.742
solver:
  dt_max: 0.5
outputs:
  snapshot_interval: 2.0
  checkpoint_interval: 50
scene:
  - type: domain
    name: harbour
    min: [-1500, -1500, -40]
    max: [1500, 1500, 40]
    walls: [xmin, xmax, ymin, ymax, zmin]
  - type: terrain
    name: dem
    file: data/hilo_grid_1_3_arsec.tif
    # The GeoTIFF stores no CRS. It is geographic lon/lat on the WGS 84 / NAD83 datum (they differ by ~1 m
    # here, a tenth of a cell) with longitudes in the 0-360 convention (204.90 = -155.10 E); the reader shifts
    # them by -360 and warns.
    source_crs: EPSG:4326
    sampling: bilinear
  - type: sea
    name: pacific
    level: 0.0
  - {type: gauge, name: ptha_gauge_1, kind: water_level, coordinates: lonlat, position: [-155.0700, 19.7576, 0]}
  - {type: gauge, name: ptha_gauge_4, kind: water_level, coordinates: lonlat, position: [-155.0700, 19.7417, 0]}
