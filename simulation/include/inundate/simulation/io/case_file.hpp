#pragma once
// case.h5: the particles of a built scene, ready to run, with what later products need (the CRS, the
// local origin, the ground without buildings, the buildings).
//
// layout (format "inundate-case-1"), written atomically (PATH.tmp, then renamed):
//   /   attributes: format = "inundate-case-1", dimension (int32), dx (float64), hash (string: of the
//       scenario's geometry and every input file), crs_wkt (string, "" for analytic scenes),
//       origin (float64[2]: the local origin in CRS coordinates, easting and northing),
//       buildings_json (string: [{id, ground, roof, wall_particles, attributes{}, footprint[[[x, y]...]...]}]),
//       gauges_json (string: gauges of gauge nodes, [{name, type, position[3], axis, direction}]),
//       inputs_json (string: ["absolute input path", ...])
//       datasets (N particles): position N x 3 float64, velocity N x 3 float64, pressure N float64,
//       kind N uint8 (attribute kind_names), id N int64, normal N x 3 float64, wall_ref N int32, body N int32
//   /terrain  (only with a terrain): dataset height ny x nx float32 (NaN = no data), attributes x0, y0
//       (local coordinates of cell (0, 0)'s centre), cell (m); 2D sections: ny = 1, x along the section
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "inundate/simulation/particles.hpp"

namespace inundate::sim::io {

inline constexpr const char* kCaseFormat = "inundate-case-1";

struct CaseTerrain {
  double x0 = 0, y0 = 0, cell = 0;
  int nx = 0, ny = 0;
  std::vector<float> height;  // ny x nx, row-major
};

struct CaseData {
  Particles particles;
  double dx = 0;
  std::string hash;
  std::string crs_wkt;
  std::array<double, 2> origin{0, 0};
  CaseTerrain terrain;  // nx = 0 when none
  std::string buildings_json = "[]";
  std::string gauges_json = "[]";
  std::string inputs_json = "[]";
};

// Throws std::runtime_error naming the file.
void write_case(const std::filesystem::path& path, const CaseData& data);
CaseData read_case(const std::filesystem::path& path);
// The stored hash, or "" when the file is missing or not a case file (never throws).
std::string read_case_hash(const std::filesystem::path& path);

}  // namespace inundate::sim::io
