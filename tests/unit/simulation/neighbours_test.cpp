// Neighbour search: the cell-grid list equals brute force, in 2D and 3D, and is deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "inundate/simulation/neighbours.hpp"

using namespace inundate::sim;

namespace {
std::vector<Vec3> random_points(std::size_t n, int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> x(n);
  for (auto& p : x) p = {u(rng), u(rng), dim == 3 ? u(rng) : 0.0};
  return x;
}

void expect_brute_force(int dim) {
  const auto x = random_points(dim == 3 ? 3000 : 2000, dim, 7u + dim);
  const double radius = dim == 3 ? 0.15 : 0.1;
  const CellGrid g = build_cell_grid(x, radius, dim);
  NeighbourList list;
  build_neighbour_list(x, g, radius, dim, list);
  ASSERT_EQ(list.particles(), x.size());
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::set<std::uint32_t> expected, found;
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i && norm2(x[i] - x[j]) < radius * radius) expected.insert(static_cast<std::uint32_t>(j));
    std::size_t count = 0;
    for (const std::uint32_t j : list.row(i)) {
      found.insert(j);
      ++count;
    }
    ASSERT_EQ(found, expected) << "particle " << i;
    ASSERT_EQ(count, found.size()) << "duplicates at " << i;
    pairs += expected.size();
  }
  EXPECT_EQ(list.pairs(), pairs);
  EXPECT_GT(pairs, x.size());  // the test means something
}
}  // namespace

TEST(Neighbours, EqualsBruteForce2D) { expect_brute_force(2); }
TEST(Neighbours, EqualsBruteForce3D) { expect_brute_force(3); }

TEST(Neighbours, CellOrderIsAPermutationAndSortsByCell) {
  const auto x = random_points(1000, 3, 3);
  const CellGrid g = build_cell_grid(x, 0.2, 3);
  auto order = cell_order(g);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);
  for (std::size_t i = 1; i < order.size(); ++i) EXPECT_LE(g.cell_of(x[order[i - 1]]), g.cell_of(x[order[i]]));
}

TEST(Neighbours, SameListTwice) {
  const auto x = random_points(1500, 2, 11);
  const CellGrid g = build_cell_grid(x, 0.1, 2);
  NeighbourList a, b;
  build_neighbour_list(x, g, 0.1, 2, a);
  build_neighbour_list(x, g, 0.1, 2, b);
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_EQ(a.code, b.code);
}

// The rows decode to the indices in search order, with differences beyond 16 bits escaped: particles spread so
// that neighbours in the list are far apart in index (every 40 000th particle sits next to particle 0's group).
TEST(Neighbours, FarIndicesAreEscaped) {
  std::vector<Vec3> x;
  for (int k = 0; k < 100000; ++k) x.push_back({static_cast<double>(k % 40000 == 0 ? 0 : 10 + k), 0.0, 0.0});
  const CellGrid g = build_cell_grid(x, 0.5, 2);
  NeighbourList list;
  build_neighbour_list(x, g, 0.5, 2, list);
  std::vector<std::uint32_t> row0(list.row(0).begin(), list.row(0).end());
  EXPECT_EQ(row0, (std::vector<std::uint32_t>{40000, 80000}));
  std::vector<std::uint32_t> row2(list.row(80000).begin(), list.row(80000).end());
  EXPECT_EQ(row2, (std::vector<std::uint32_t>{0, 40000}));
  EXPECT_EQ(list.pairs(), 6u);
  EXPECT_TRUE(list.row(5).empty());
  EXPECT_EQ(list.code.size(), 3u * 7 + 1);  // three rows of a head, two escaped indices and two words; the trailing word
}
