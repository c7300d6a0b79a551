#pragma once
// Raw storage that only grows, lent in turn to the arrays of phases of a step whose lives do not overlap: the
// pressure Poisson system's entries live in it from the assembly to the solve, the corrector's arrays after the
// solve, the neighbour search's sorted positions before the assembly (IsphSolver). One block for all of them is
// the largest of their sizes, not their sum. It grows with headroom and is never given back between steps: fresh
// pages cost more than the arithmetic (allocating and touching 250 MB took 0.85–1.3 s on the 2-core machine).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <span>
#include <type_traits>

namespace inundate::sim {

class WorkBuffer {
 public:
  static constexpr std::size_t kAlign = 64;

  // Bytes that `count` elements of T take in a layout (each array starts on a multiple of kAlign).
  template <class T>
  static constexpr std::size_t bytes_for(std::size_t count) {
    return (count * sizeof(T) + kAlign - 1) / kAlign * kAlign;
  }

  std::size_t capacity() const { return size_; }

  // Makes the buffer at least `bytes` long. When it grows, the first `keep` bytes are copied into the new block and
  // the rest is undefined; it grows by a fifth more than asked, so that a system that grows a little every step
  // does not take a fresh block every step.
  void reserve(std::size_t bytes, std::size_t keep = 0) {
    if (bytes <= size_) return;
    const std::size_t grown = bytes + bytes / 5;
    Block block(static_cast<std::byte*>(::operator new(grown, std::align_val_t{kAlign})));
    if (keep > 0 && data_) std::memcpy(block.get(), data_.get(), std::min(keep, size_));
    data_ = std::move(block);  // the old block is freed after the copy
    size_ = grown;
  }

  // `count` elements of T from byte `offset` (a multiple of kAlign, inside the buffer): the storage is reused, its
  // elements' values are whatever the bytes hold (write before reading, as a fresh array of the kind would need).
  template <class T>
  std::span<T> array(std::size_t offset, std::size_t count) {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
    static_assert(alignof(T) <= kAlign);
    if (count == 0) return {};
    return {std::launder(reinterpret_cast<T*>(data_.get() + offset)), count};
  }
  template <class T>
  std::span<const T> array(std::size_t offset, std::size_t count) const {
    if (count == 0) return {};
    return {std::launder(reinterpret_cast<const T*>(data_.get() + offset)), count};
  }

 private:
  struct Free {
    void operator()(std::byte* b) const { ::operator delete(b, std::align_val_t{kAlign}); }
  };
  using Block = std::unique_ptr<std::byte[], Free>;
  Block data_;
  std::size_t size_ = 0;
};

}  // namespace inundate::sim
