#include "inundate/simulation/neighbours.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace inundate::sim {

std::size_t CellGrid::cell_of(const Vec3& x) const {
  auto clampi = [](double v, int n) { return std::clamp(static_cast<int>(std::floor(v)), 0, n - 1); };
  const int i = clampi((x.x - origin.x) / cell, nx);
  const int j = clampi((x.y - origin.y) / cell, ny);
  const int k = clampi((x.z - origin.z) / cell, nz);
  return (static_cast<std::size_t>(k) * ny + j) * nx + i;
}

CellGrid build_cell_grid(const std::vector<Vec3>& x, double cell, int dimension) {
  CellGrid g;
  g.cell = cell;
  if (x.empty()) {
    g.cell_start.assign(2, 0);
    return g;
  }
  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
          std::numeric_limits<double>::max()};
  Vec3 hi = -lo;
  for (const Vec3& p : x)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  g.origin = lo;
  auto count = [&](int d) {
    const double n = std::floor((hi[d] - lo[d]) / cell) + 1.0;
    if (n > 1.0e7) throw std::runtime_error("neighbour grid: particles spread over too many cells (diverged?)");
    return static_cast<int>(n);
  };
  g.nx = count(0);
  g.ny = count(1);
  g.nz = dimension == 3 ? count(2) : 1;
  if (static_cast<double>(g.nx) * g.ny * g.nz > 4.0e8)
    throw std::runtime_error("neighbour grid: more than 4e8 cells (particles far apart, diverged?)");

  const std::size_t ncell = g.cells();
  std::vector<std::uint32_t> cell_index(x.size());
  g.cell_start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    cell_index[i] = static_cast<std::uint32_t>(g.cell_of(x[i]));
    ++g.cell_start[cell_index[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) g.cell_start[c + 1] += g.cell_start[c];
  g.sorted.resize(x.size());
  std::vector<std::uint32_t> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  for (std::size_t i = 0; i < x.size(); ++i) g.sorted[fill[cell_index[i]]++] = static_cast<std::uint32_t>(i);
  return g;
}

namespace {

// Appends the neighbours of particles [begin, end) to `out` and writes each row's length to counts[i + 1].
// `xs` holds the positions in the grid's sorted order, so that the candidates of a row of cells are read
// contiguously; each candidate is written and kept or overwritten without a branch (the cell rows are
// contiguous ranges of the sorted array, three cells each in 3D).
void neighbours_of_range(const std::vector<Vec3>& x, std::span<const Vec3> xs, const CellGrid& g, double r2,
                         int reach, int dimension, const std::vector<std::uint8_t>* owners, std::size_t begin,
                         std::size_t end, std::vector<std::uint32_t>& out, std::vector<std::int64_t>& counts) {
  const int kz = dimension == 3 ? reach : 0;
  constexpr int kMaxRanges = 64;
  std::uint32_t range_start[kMaxRanges], range_end[kMaxRanges];
  for (std::size_t i = begin; i < end; ++i) {
    if (owners && !(*owners)[i]) continue;  // an empty row (counts[i + 1] stays 0)
    const Vec3 xi = x[i];
    const int ci = std::clamp(static_cast<int>(std::floor((xi.x - g.origin.x) / g.cell)), 0, g.nx - 1);
    const int cj = std::clamp(static_cast<int>(std::floor((xi.y - g.origin.y) / g.cell)), 0, g.ny - 1);
    const int ck = std::clamp(static_cast<int>(std::floor((xi.z - g.origin.z) / g.cell)), 0, g.nz - 1);
    int ranges = 0;
    std::size_t candidates = 0;
    for (int dk = -kz; dk <= kz; ++dk) {
      const int k = ck + dk;
      if (k < 0 || k >= g.nz) continue;
      for (int dj = -reach; dj <= reach; ++dj) {
        const int j = cj + dj;
        if (j < 0 || j >= g.ny) continue;
        const std::size_t row = (static_cast<std::size_t>(k) * g.ny + j) * g.nx;
        const int i0 = std::max(ci - reach, 0), i1 = std::min(ci + reach, g.nx - 1);
        range_start[ranges] = g.cell_start[row + i0];
        range_end[ranges] = g.cell_start[row + i1 + 1];
        candidates += range_end[ranges] - range_start[ranges];
        ++ranges;
      }
    }
    const std::size_t before = out.size();
    out.resize(before + candidates);
    std::uint32_t* w = out.data() + before;
    std::size_t kept = 0;
    const auto self = static_cast<std::uint32_t>(i);
    if (owners && (*owners)[i] == 2) {  // only the neighbours that own a full row
      for (int r = 0; r < ranges; ++r)
        for (std::uint32_t q = range_start[r]; q < range_end[r]; ++q) {
          const std::uint32_t jdx = g.sorted[q];
          w[kept] = jdx;
          kept += static_cast<std::size_t>((norm2(xs[q] - xi) < r2) & ((*owners)[jdx] == 1));
        }
    } else {
      for (int r = 0; r < ranges; ++r)
        for (std::uint32_t q = range_start[r]; q < range_end[r]; ++q) {
          const std::uint32_t jdx = g.sorted[q];
          w[kept] = jdx;
          kept += static_cast<std::size_t>((norm2(xs[q] - xi) < r2) & (jdx != self));
        }
    }
    out.resize(before + kept);
    counts[i + 1] = static_cast<std::int64_t>(kept);
  }
}

// Writes the rows of particles [begin, end) of `pairs` (as neighbours_of_range wrote them, with each row's length
// in counts[i + 1]) into `out` in the list's code (NeighbourList) and returns the words written; counts[i + 1]
// becomes the row's length in words.
std::size_t encode_rows(const std::vector<std::uint32_t>& pairs, std::size_t begin, std::size_t end,
                        std::vector<std::int64_t>& counts, std::vector<std::uint16_t>& out) {
  // At most a head word per row and three words per pair, written through a pointer; `out` only grows, so that a
  // reused buffer is not zeroed again.
  const std::size_t bound = pairs.size() * 3 + (end - begin);
  if (out.size() < bound) out.resize(bound);
  std::uint16_t* w = out.data();
  const std::uint32_t* q = pairs.data();
  for (std::size_t i = begin; i < end; ++i) {
    const std::size_t n = static_cast<std::size_t>(counts[i + 1]);
    if (n == 0) continue;  // no words
    if (n > 0xffff) throw std::runtime_error("neighbour list: more than 65535 neighbours of one particle");
    std::uint16_t* const head = w++;
    std::int64_t previous = static_cast<std::int64_t>(i);
    for (std::size_t k = 0; k < n; ++k) {  // the escaped indices, after the head
      const std::int64_t d = static_cast<std::int64_t>(q[k]) - previous;
      if (d <= -32768 || d >= 32768) [[unlikely]] {
        *w++ = static_cast<std::uint16_t>(q[k] & 0xffffu);
        *w++ = static_cast<std::uint16_t>(q[k] >> 16);
      }
      previous = q[k];
    }
    *head = static_cast<std::uint16_t>((w - head - 1) / 2);
    previous = static_cast<std::int64_t>(i);
    for (std::size_t k = 0; k < n; ++k) {  // one word per neighbour
      const std::int64_t d = static_cast<std::int64_t>(q[k]) - previous;
      *w++ = d <= -32768 || d >= 32768 ? NeighbourList::kEscape
                                       : static_cast<std::uint16_t>(static_cast<std::int16_t>(d));
      previous = q[k];
    }
    q += n;
    counts[i + 1] = static_cast<std::int64_t>(w - head);
  }
  return static_cast<std::size_t>(w - out.data());
}

}  // namespace

void build_neighbour_list(const std::vector<Vec3>& x, const CellGrid& g, double radius, int dimension,
                          NeighbourList& out, const std::vector<std::uint8_t>* owners, std::span<Vec3> scratch) {
  // Cells may be smaller than the radius: the stencil reaches ceil(radius/cell) cells each way (the solver uses
  // cells of half the radius: 125 cells and about 230 candidates per particle in 3D instead of 27 and 400).
  const int reach = static_cast<int>(std::ceil(radius / g.cell - 1e-9));
  if ((2 * reach + 1) * (dimension == 3 ? 2 * reach + 1 : 1) > 64)
    throw std::invalid_argument("neighbour list: cells smaller than a third of the radius");
  const std::size_t n = x.size();
  if (n >= (std::size_t{1} << 32) - 1) throw std::invalid_argument("neighbour list: more than 2^32 - 2 particles");
  const double r2 = radius * radius;
  out.radius = radius;
  out.offset.assign(n + 1, 0);
  // The list is written in place: rounds of small chunks, each into its own buffers (dynamic schedule), appended
  // in order. So the only other memory is the buffers (a few MB), where per-thread lists for the whole range
  // doubled the list's memory while they were copied (the process's peak at 10^6 particles). The code keeps
  // its capacity from the last step, 20% more than that step's words; the first call counts them first.
  std::vector<Vec3> own;
  if (scratch.size() < n) {
    own.resize(n);
    scratch = own;
  }
  const std::span<Vec3> xs = scratch.first(n);
#pragma omp parallel for schedule(static)
  for (std::size_t q = 0; q < n; ++q) xs[q] = x[g.sorted[q]];
  const std::size_t previous = out.code.size();
  out.code.clear();
  if (previous == 0 && out.code.capacity() == 0) {
    std::size_t words = 0;
#pragma omp parallel reduction(+ : words)
    {
      std::vector<std::uint32_t> pairs;
      std::vector<std::uint16_t> code;
      std::vector<std::int64_t> counts;
#pragma omp for schedule(dynamic, 4096)
      for (std::size_t i = 0; i < n; ++i) {
        pairs.clear();
        neighbours_of_range(x, xs, g, r2, reach, dimension, owners, i, i + 1, pairs, out.offset);  // rewritten below
        words += encode_rows(pairs, i, i + 1, out.offset, code);
      }
    }
    out.code.reserve(words + words / 5 + 1);
  } else if (out.code.capacity() < previous + previous / 10) {
    std::vector<std::uint16_t>().swap(out.code);  // freed before the new block: no copy, no overlap
    out.code.reserve(previous + previous / 5);
  }
  constexpr std::size_t kChunk = 1024;
  const int nthreads = omp_get_max_threads();
  const std::size_t per_round = static_cast<std::size_t>(4 * nthreads);
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<std::vector<std::uint32_t>> pairs(per_round);
  std::vector<std::vector<std::uint16_t>> code(per_round);
  std::vector<std::size_t> found(per_round), used(per_round);
  std::size_t total = 0;
  for (std::size_t first = 0; first < chunks; first += per_round) {
    const std::size_t last = std::min(chunks, first + per_round);
#pragma omp parallel for schedule(dynamic, 1) num_threads(nthreads)
    for (std::size_t c = first; c < last; ++c) {
      const std::size_t b = c * kChunk, e = std::min(n, (c + 1) * kChunk);
      std::vector<std::uint32_t>& mine = pairs[c - first];
      mine.clear();
      neighbours_of_range(x, xs, g, r2, reach, dimension, owners, b, e, mine, out.offset);
      found[c - first] = mine.size();
      used[c - first] = encode_rows(mine, b, e, out.offset, code[c - first]);
    }
    for (std::size_t c = first; c < last; ++c) {
      const auto& words = code[c - first];
      out.code.insert(out.code.end(), words.begin(), words.begin() + static_cast<std::ptrdiff_t>(used[c - first]));
      total += found[c - first];
    }
  }
  out.code.push_back(0);  // read ahead by the last row's iterator
  out.pair_count = total;
  for (std::size_t i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
}

std::vector<std::uint32_t> cell_order(const CellGrid& grid) { return grid.sorted; }

}  // namespace inundate::sim
