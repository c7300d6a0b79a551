// Temporary stand-in until the benchmark lands.
#include "inundate/tools/bench.hpp"

#include <cstdio>

namespace inundate::tools {

int run_bench(const BenchOptions&) {
  std::fprintf(stderr, "inundate bench: not implemented\n");
  return 1;
}

}  // namespace inundate::tools
