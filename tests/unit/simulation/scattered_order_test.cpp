// The compressed neighbour list and PPE rows (differences in 16 bits, larger ones escaped: neighbours.hpp,
// pressure_solver.hpp) through a whole solver step: a 2D tank of still water with 144 000 fluid particles, once in
// lattice order and once, without reordering, with the even lattice columns first and the odd ones after them, so
// that every particle's neighbours in the other half are about 72 000 indices away: beyond the 2^15 of the list's
// differences and the 2^16 of the PPE's column steps. The two steps must agree to the rounding of their different
// summation orders.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "inundate/simulation/isph/isph_solver.hpp"

using namespace inundate::sim;

namespace {

constexpr double kDx = 0.01;
constexpr int kColumns = 600, kRows = 240, kLayers = 3;

Particles still_tank() {
  Particles p;
  p.dimension = 2;
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kColumns; ++i) p.add({(i + 0.5) * kDx, (j + 0.5) * kDx, 0}, Kind::Fluid);
  for (int l = 0; l < kLayers; ++l) {
    for (int i = -kLayers; i < kColumns + kLayers; ++i) p.add({(i + 0.5) * kDx, -(l + 0.5) * kDx, 0}, Kind::Wall, {0, 1, 0});
    for (int j = 0; j < kRows + 5; ++j) {
      p.add({-(l + 0.5) * kDx, (j + 0.5) * kDx, 0}, Kind::Wall, {1, 0, 0});
      p.add({(kColumns + l + 0.5) * kDx, (j + 0.5) * kDx, 0}, Kind::Wall, {-1, 0, 0});
    }
  }
  return p;
}

IsphConfig config() {
  IsphConfig c;
  c.dimension = 2;
  c.dx = kDx;
  c.h = 1.3 * kDx;
  c.reorder_interval = 0;
  c.ppe_tolerance = 1e-11;  // so that the two solves, preconditioned differently, agree far below the test's threshold
  c.surface_pressure = 0.5 * 1000.0 * 9.81 * kDx;
  return c;
}

// Pressure and velocity by particle id after one step.
struct State {
  std::vector<double> pressure;
  std::vector<Vec3> velocity;
  StepReport report;
  std::size_t escaped_words = 0;
  std::size_t escaped_columns = 0;  // PPE entries stored with a step of 0
};

State step(Particles p) {
  IsphSolver solver(config());
  PhaseTimes times;
  State s;
  s.report = solver.step(p, 2e-4, 1, times);
  s.pressure.resize(p.size());
  s.velocity.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.pressure[p.id[i]] = p.pressure[i];
    s.velocity[p.id[i]] = p.velocity[i];
  }
  const NeighbourList& list = solver.neighbours();
  s.escaped_words = static_cast<std::size_t>(std::count(list.code.begin(), list.code.end(), NeighbourList::kEscape));
  const PoissonSystem& system = solver.pressure_system();
  s.escaped_columns = static_cast<std::size_t>(system.row_start.back() - system.upper_entries);
  return s;
}

}  // namespace

TEST(ScatteredOrder, CompressedRowsGiveTheStepOfTheLatticeOrder) {
  const Particles lattice = still_tank();
  Particles scattered = lattice;
  std::vector<std::uint32_t> order;  // new index k takes old index order[k]
  for (int parity = 0; parity < 2; ++parity)
    for (int j = 0; j < kRows; ++j)
      for (int i = parity; i < kColumns; i += 2) order.push_back(static_cast<std::uint32_t>(j * kColumns + i));
  for (std::size_t k = static_cast<std::size_t>(kColumns) * kRows; k < lattice.size(); ++k)
    order.push_back(static_cast<std::uint32_t>(k));
  scattered.permute(order);

  const State a = step(lattice), b = step(scattered);
  ASSERT_GT(a.report.ppe_unknowns, 2 * 65536 + 4000);
  EXPECT_EQ(a.report.ppe_unknowns, b.report.ppe_unknowns);
  // Escapes in lattice order only where the fluid meets the walls (added after it); in the split order in most rows.
  EXPECT_GT(b.escaped_words, 20 * a.escaped_words);
  EXPECT_GT(b.escaped_words, lattice.size());
  EXPECT_EQ(a.escaped_columns, 0u);
  EXPECT_GT(b.escaped_columns, lattice.size() / 3);
  double dp = 0.0, pmax = 0.0, du = 0.0;
  for (std::size_t k = 0; k < a.pressure.size(); ++k) {
    dp = std::max(dp, std::abs(a.pressure[k] - b.pressure[k]));
    pmax = std::max(pmax, std::abs(a.pressure[k]));
    du = std::max(du, norm(a.velocity[k] - b.velocity[k]));
  }
  std::printf("[scattered order] %lld unknowns, %zu escaped PPE columns, %zu escaped list words; largest pressure difference %.2e Pa of %.1f Pa "
              "(threshold 1e-8 relative), velocity %.2e m/s (threshold 1e-9); %zu escaped words in lattice order\n",
              static_cast<long long>(b.report.ppe_unknowns), b.escaped_columns, b.escaped_words, dp, pmax, du, a.escaped_words);
  EXPECT_LT(dp, 1e-8 * pmax);
  EXPECT_LT(du, 1e-9);
}
