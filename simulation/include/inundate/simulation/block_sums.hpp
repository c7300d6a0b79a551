#pragma once
// Sums over particles (or rows) that come out the same bit for bit on any number of OpenMP threads: the indices
// are cut into fixed blocks of kSumBlock, each block summed in index order by one thread, then the blocks in order.
// An OpenMP reduction(+) instead adds the threads' partial sums, whose split depends on the thread count.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace inundate::sim {

inline constexpr std::int64_t kSumBlock = 4096;

// Σ_{0 ≤ i < n} term(i), `term` returning std::array<double, K>.
template <std::size_t K, class Term>
std::array<double, K> block_sums(std::int64_t n, Term term) {
  const std::int64_t blocks = (n + kSumBlock - 1) / kSumBlock;
  std::vector<std::array<double, K>> partial(static_cast<std::size_t>(std::max<std::int64_t>(blocks, 0)));
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    std::array<double, K> sum{};
    const std::int64_t end = std::min(n, (b + 1) * kSumBlock);
    for (std::int64_t i = b * kSumBlock; i < end; ++i) {
      const std::array<double, K> t = term(i);
      for (std::size_t k = 0; k < K; ++k) sum[k] += t[k];
    }
    partial[static_cast<std::size_t>(b)] = sum;
  }
  std::array<double, K> total{};
  for (const auto& s : partial)
    for (std::size_t k = 0; k < K; ++k) total[k] += s[k];
  return total;
}

}  // namespace inundate::sim
