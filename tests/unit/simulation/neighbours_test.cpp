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
    for (auto q = list.begin(i); q < list.end(i); ++q) found.insert(list.index[q]);
    ASSERT_EQ(found, expected) << "particle " << i;
    ASSERT_EQ(static_cast<std::size_t>(list.end(i) - list.begin(i)), found.size()) << "duplicates at " << i;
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
  EXPECT_EQ(a.index, b.index);
}
