#pragma once
// `inundate bench`: timing of solver steps on generated cases of given sizes.
#include <vector>

namespace inundate::tools {

struct BenchOptions {
  std::vector<long> particles{100000, 1000000};
  int steps = 5;
  int threads = 0;
};

// Returns the process exit code.
int run_bench(const BenchOptions& options);

}  // namespace inundate::tools
