#pragma once
// Inundation maps: per cell of a regular horizontal grid in the local frame, the worst the flow did.
//
// At each update, from the fluid particles of the cell:
//   η = highest fluid particle elevation in the cell + Δx/2 (3D: z; 2D: y, cells along x)
//   h = η − ground (the ground at the cell centre: bilinear in the case's ground grid, else `floor`)
//   speed = max |u| of the cell's fluid particles, momentum flux = h · speed²
// and the accumulators: depth_max, speed_max, momentum_flux_max (over updates with fluid in the cell),
// arrival_time (first update time with h > threshold; NaN never), duration (the sum of the time since the
// previous update over updates with h > threshold). A cell is "wet" once arrival_time is a number.
// Cells whose centre lies inside a building footprint are marked `building` and never accumulate.
//
// Everything is in plain arrays (MaxFieldsState) so that a checkpoint can store it and a resumed run
// continue bit for bit. The update is serial over the particles and order-independent (max and
// first-time only), so it is deterministic.
#include <array>
#include <cstdint>
#include <vector>

#include "inundate/simulation/particles.hpp"

namespace inundate::sim::fields {

// Cell (i, j) covers [x0 + i·cell, x0 + (i+1)·cell) × [y0 + j·cell, y0 + (j+1)·cell); row j = 0 is the
// south (lowest y) row. 2D: ny = 1 and y0 is unused (cells along x).
struct MapGrid {
  double x0 = 0, y0 = 0;  // the south-west corner of cell (0, 0), local frame
  double cell = 0;
  int nx = 0, ny = 0;
  std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  double centre_x(int i) const { return x0 + (i + 0.5) * cell; }
  double centre_y(int j) const { return y0 + (j + 0.5) * cell; }
};

struct MaxFieldsState {
  MapGrid grid;
  int dimension = 3;
  double dx = 0;                  // particle spacing (η = top particle + dx/2)
  double threshold = 0.1;         // m: wet when h > threshold
  double last_update_time = 0;    // s; NaN before the first update
  std::int64_t updates = 0;
  // nx·ny each, row-major, row 0 south.
  std::vector<double> ground;             // m (NaN: no ground data, never wet)
  std::vector<std::uint8_t> building;     // 1 inside a building footprint
  std::vector<double> depth_max;          // m, NaN when no fluid was ever in the cell
  std::vector<double> speed_max;          // m/s, NaN likewise
  std::vector<double> momentum_flux_max;  // m³/s², NaN likewise
  std::vector<double> arrival_time;       // s, NaN never wet
  std::vector<double> duration;           // s wet
};

// The ground grid of a case (io::CaseTerrain's layout): cell (0, 0)'s centre at (x0, y0), row 0 south.
struct GroundSamples {
  double x0 = 0, y0 = 0, cell = 0;
  int nx = 0, ny = 0;
  const std::vector<float>* height = nullptr;  // ny × nx; nullptr or empty: no ground grid
};

using Ring = std::vector<std::array<double, 2>>;
using Footprint = std::vector<Ring>;  // even-odd over all rings (outer rings and holes)

// Bilinear in the ground grid at (x, y), clamped to its edges (2D, ny = 1: linear along x).
double sample_ground(const GroundSamples& ground, double x, double y);

// Even-odd point in polygon over all rings.
bool inside_footprint(const Footprint& footprint, double x, double y);

// Horizontal distance from (x, y) to a footprint: 0 inside it, else to its nearest edge.
double footprint_distance(const Footprint& footprint, double x, double y);

// The grid over [lo, hi] (local x, y; 2D: x only) with square cells of `cell`, covering it entirely.
MapGrid grid_over(double lo_x, double lo_y, double hi_x, double hi_y, double cell, int dimension);

class MaxFields {
 public:
  MaxFields() = default;
  // `floor`: the ground where there is no ground grid. Footprints only apply in 3D.
  MaxFields(const MapGrid& grid, int dimension, double dx, double threshold, const GroundSamples& ground,
            double floor, const std::vector<Footprint>& buildings);
  explicit MaxFields(MaxFieldsState state) : s_(std::move(state)) {}

  // One update at `time` (after the step). Fluid particles outside the grid are ignored.
  void update(const Particles& p, double time);

  const MaxFieldsState& state() const { return s_; }
  MaxFieldsState& state() { return s_; }

 private:
  MaxFieldsState s_;
  std::vector<double> top_, speed_;  // per update scratch
};

}  // namespace inundate::sim::fields
