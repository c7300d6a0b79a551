#pragma once
// `inundate bench`: a 3D dam break at chosen particle counts, a few steps each; prints time per step by phase,
// PPE iterations, neighbour pairs per second and memory per particle. Figures, never a pass/fail.
#include <string>
#include <vector>

namespace inundate::tools {

struct BenchOptions {
  std::vector<long> particles{100000, 1000000};
  int steps = 5;
  int threads = 0;
  std::string pressure_solver = "cg-two-level";  // cg-two-level | cg | bicgstab | bicgstab-ilut
};

int run_bench(const BenchOptions& options);

}  // namespace inundate::tools
