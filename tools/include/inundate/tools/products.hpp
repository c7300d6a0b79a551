#pragma once
// Inundation products of a run, from its maps (sim::fields::MaxFields):
//   3D: depth_max.tif, arrival_time.tif, speed_max.tif, momentum_flux_max.tif, duration.tif (Float32, one
//       band, nodata -9999 where never wet and inside buildings; georeferenced in the case CRS, north up,
//       row 0 north; without a CRS a local-frame geotransform and no CRS), a PNG quicklook of each (colour
//       ramp, a colour bar with its min and max drawn in a 5x7 pixel font and also stored as PNG text
//       metadata legend_min / legend_max / units, building outlines in black); with buildings also
//       exposure.csv and exposure.geojson (per building: depth_max_around, momentum_flux_max_around, and with
//       debris the largest force of debris on the building and the impulse it received, from impacts.csv);
//       with debris debris_tracks.geojson (a LineString Z per body: its centre of mass over the run, with
//       distance, displacement and speed_max) and the tracks drawn on the quicklooks (red, a square at the start).
//   2D: profiles.csv (x, ground, depth_max, speed_max, momentum_flux_max, arrival_time, duration).
// `inundate products RUN_DIR` makes them again from RUN_DIR/case.h5 and RUN_DIR/checkpoint.h5.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/scenarios/scenario.hpp"
#include "inundate/simulation/fields/max_fields.hpp"
#include "inundate/tools/debris_tracks.hpp"

namespace inundate::tools {

inline constexpr float kProductNodata = -9999.0f;

struct ProductInputs {
  sim::fields::MaxFieldsState maps;
  std::string crs_wkt;                 // "" for analytic scenes
  std::array<double, 2> origin{0, 0};  // the local origin in CRS coordinates
  std::vector<geometry::BuildingRecord> buildings;
  // Per building (empty: no debris in the run): the largest total force of the debris on it in one step (N) and
  // the sum of the impulses' magnitudes it received (N s), from impacts.csv.
  std::vector<double> debris_force_max, debris_impulse;
  // The debris bodies' tracks (empty: no debris), from bodies.csv (debris_tracks.hpp).
  std::vector<DebrisTrack> tracks;
};

// The two debris figures above from a run's impacts.csv (building_impacts.hpp); a missing file gives empty vectors.
// Throws std::runtime_error naming the file for a row that names a building outside [0, building_count).
void read_impact_totals(const std::filesystem::path& impacts_csv, std::size_t building_count, ProductInputs& inputs);

// The maps a run of `scenario` keeps over its seeded case (outputs.maps; README, Outputs).
sim::fields::MaxFields make_max_fields(const scenarios::Scenario& scenario, const geometry::SeedResult& seed);

// Writes the products into `dir` (each file atomically); returns the files written. Throws
// std::runtime_error naming the file.
std::vector<std::filesystem::path> write_products(const std::filesystem::path& dir, const ProductInputs& inputs);

// RUN_DIR/case.h5 (CRS, origin, buildings) and the maps of RUN_DIR/checkpoint.h5 (/fields_end, else /fields).
ProductInputs read_product_inputs(const std::filesystem::path& run_dir);

}  // namespace inundate::tools
