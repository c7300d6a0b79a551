#pragma once
// Uniform-grid neighbour search with a counting sort of particles into cells. One list per step,
// built once and reused by every operator (ARCHITECTURE.md, "Inside simulation/").
#include <cstddef>
#include <cstdint>
#include <vector>

#include "inundate/simulation/vec3.hpp"

namespace inundate::sim {

// Compressed rows: the neighbours of particle i (self excluded) are
// index[offset[i]] … index[offset[i+1]-1], in increasing order of cell and index (deterministic).
struct NeighbourList {
  std::vector<std::int64_t> offset;
  std::vector<std::uint32_t> index;
  double radius = 0.0;

  std::size_t particles() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t pairs() const { return index.size(); }
  std::int64_t begin(std::size_t i) const { return offset[i]; }
  std::int64_t end(std::size_t i) const { return offset[i + 1]; }
};

struct CellGrid {
  Vec3 origin;
  double cell = 0.0;
  int nx = 1, ny = 1, nz = 1;
  std::vector<std::uint32_t> cell_start;  // size cells+1
  std::vector<std::uint32_t> sorted;      // particle indices ordered by cell
  std::size_t cells() const { return static_cast<std::size_t>(nx) * ny * nz; }
  std::size_t cell_of(const Vec3& x) const;
};

// Counting sort of particles into cells of size `cell`.
CellGrid build_cell_grid(const std::vector<Vec3>& x, double cell, int dimension);

// All pairs closer than `radius` (strictly); the grid's cells may be smaller than the radius. With `owners`:
// owners[i] == 0 gives particle i an empty row (it still appears in the rows of its neighbours), 1 a full row, 2 a
// row of only the neighbours j with owners[j] == 1.
void build_neighbour_list(const std::vector<Vec3>& x, const CellGrid& grid, double radius, int dimension,
                          NeighbourList& out, const std::vector<std::uint8_t>* owners = nullptr);

// Order that sorts particles by cell (for memory locality); feed to Particles::permute.
std::vector<std::uint32_t> cell_order(const CellGrid& grid);

}  // namespace inundate::sim
