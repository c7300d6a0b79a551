#pragma once
// The tracks of a run's debris bodies, from its bodies.csv (one row per body at each gauge sampling time):
// the path of each body's centre of mass in the local frame, with the figures a map legend wants.
// Products write them as debris_tracks.geojson (LineString Z per body, in the scenario CRS) and draw them on
// the PNG quicklooks (products.hpp).
#include <array>
#include <filesystem>
#include <vector>

namespace inundate::tools {

struct DebrisTrack {
  int body = 0;                               // bodies.csv's `body`: debris nodes in scene order from 0
  std::vector<std::array<double, 4>> points;  // t, x, y, z of the centre of mass (local frame), in time order
  double distance = 0.0;                      // horizontal path length (m)
  double displacement = 0.0;                  // horizontal distance from the first point to the last (m)
  double speed_max = 0.0;                     // largest |v| in the rows (m/s)
};

// One track per body id found, ordered by id. A missing file gives none; a file without the columns
// time, body, x, y, z, vx, vy, vz throws std::runtime_error naming it; a row naming a negative or
// non-integer body throws naming the file and the row's time.
std::vector<DebrisTrack> read_debris_tracks(const std::filesystem::path& bodies_csv);

}  // namespace inundate::tools
