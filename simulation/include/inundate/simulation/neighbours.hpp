#pragma once
// Uniform-grid neighbour search with a counting sort of particles into cells. One list per step,
// built once and reused by every operator (ARCHITECTURE.md, "Inside simulation/").
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <span>
#include <vector>

#include "inundate/simulation/vec3.hpp"

namespace inundate::sim {

// Compressed rows: the neighbours of particle i (self excluded), in increasing order of cell and index
// (deterministic), read with `for (std::uint32_t j : list.row(i))`.
//
// Each neighbour is stored as the difference from the one before it (from i for the first) in one 16-bit word,
// where it fits in [−32767, 32767]; otherwise the word is an escape and the index is taken whole from the row's
// head. With the particles in cell order most differences are small (the candidates of a row of cells are
// contiguous), so a pair takes a little over 2 bytes instead of 4: the list was the largest array of a step (about
// 260 of 906 bytes per particle at 10⁶ particles). A non-empty row is
//   [k | the k escaped indices, two words each (low, high) | one word per neighbour];
// an empty row has no words. Every neighbour has one word at a fixed step, so that the loads of a row do not
// wait on each other (a variable width, the escaped index inline, made every operator's loop 10% slower).
struct NeighbourList {
  static constexpr std::uint16_t kEscape = 0x8000;  // the difference −32768, never stored as one

  std::vector<std::int64_t> offset;  // size particles+1: row i is code[offset[i]] … code[offset[i+1]-1]
  std::vector<std::uint16_t> code;   // the rows, then one zero word (decoding reads a word ahead)
  std::size_t pair_count = 0;
  double radius = 0.0;

  class Iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = std::uint32_t;
    using difference_type = std::ptrdiff_t;
    using pointer = const std::uint32_t*;
    using reference = std::uint32_t;
    Iterator(const std::uint16_t* word, const std::uint16_t* escaped, std::uint32_t previous)
        : word_(word), escaped_(escaped), j_(previous) {}
    std::uint32_t operator*() const { return j_; }
    bool operator!=(const Iterator& other) const { return word_ != other.word_; }
    bool operator==(const Iterator& other) const { return word_ == other.word_; }
    // Moves to the next word and decodes it (past a row's last one this reads the next row's first word or the
    // trailing zero: harmless, the end compares by position).
    Iterator& operator++() {
      ++word_;
      decode();
      return *this;
    }
    void decode() {
      const std::uint16_t w = *word_;
      if (w == kEscape) [[unlikely]] {
        j_ = static_cast<std::uint32_t>(escaped_[0]) | (static_cast<std::uint32_t>(escaped_[1]) << 16);
        escaped_ += 2;
      } else {
        j_ += static_cast<std::uint32_t>(static_cast<std::int32_t>(static_cast<std::int16_t>(w)));
      }
    }

   private:
    const std::uint16_t* word_;
    const std::uint16_t* escaped_;
    std::uint32_t j_;
  };

  struct Row {
    const std::uint16_t* first;
    const std::uint16_t* last;
    std::uint32_t self;
    Iterator begin() const {
      if (first == last) return end();
      Iterator it(first + 1 + 2 * static_cast<std::size_t>(*first), first + 1, self);
      it.decode();
      return it;
    }
    Iterator end() const { return Iterator(last, last, 0); }
    bool empty() const { return first == last; }
  };

  std::size_t particles() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t pairs() const { return pair_count; }
  Row row(std::size_t i) const {
    return Row{code.data() + offset[i], code.data() + offset[i + 1], static_cast<std::uint32_t>(i)};
  }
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
// row of only the neighbours j with owners[j] == 1. `scratch` (optional, one entry per particle) is a work array of
// the caller's (the positions in the grid's order are copied into it), so that the search needs no memory of its
// own for them.
void build_neighbour_list(const std::vector<Vec3>& x, const CellGrid& grid, double radius, int dimension,
                          NeighbourList& out, const std::vector<std::uint8_t>* owners = nullptr,
                          std::span<Vec3> scratch = {});

// Order that sorts particles by cell (for memory locality); feed to Particles::permute.
std::vector<std::uint32_t> cell_order(const CellGrid& grid);

}  // namespace inundate::sim
