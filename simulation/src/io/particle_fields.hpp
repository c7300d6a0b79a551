#pragma once
// Internal: the per-particle datasets shared by run.h5, checkpoint.h5 and particle dumps.
#include <hdf5.h>

#include <string>
#include <string_view>

#include "inundate/simulation/particles.hpp"

namespace inundate::sim::io::detail {

// Which particle arrays to write; each becomes one dataset named after the field.
enum FieldMask : unsigned {
  kPosition = 1u << 0,  // N x 3 float64
  kVelocity = 1u << 1,  // N x 3 float64
  kPressure = 1u << 2,  // N float64
  kKind = 1u << 3,      // N uint8, attribute kind_names = kind_names_csv()
  kId = 1u << 4,        // N int64
  kNormal = 1u << 5,    // N x 3 float64
  kWallRef = 1u << 6,   // N int32
  kBody = 1u << 7,      // N int32
  kSnapshotFields = kPosition | kVelocity | kPressure | kKind | kId,
  kAllFields = kSnapshotFields | kNormal | kWallRef | kBody,
};

// Writes the selected arrays of `p` as datasets under `loc` (whose path is `where`).
void write_particle_fields(hid_t loc, std::string_view where, const Particles& p, unsigned fields,
                           const std::string& file);

// Reads every array (kAllFields) of `n` particles from `loc` into `p` (resized to n), bit for bit.
// Refuses wrong shapes or types, a kind_names attribute other than kind_names_csv(), kind values out
// of range, and wall_ref values that are neither -1 nor a particle index.
void read_particle_fields(hid_t loc, std::string_view where, std::size_t n, Particles& p, const std::string& file);

}  // namespace inundate::sim::io::detail
