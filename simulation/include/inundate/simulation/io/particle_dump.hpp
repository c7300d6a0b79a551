#pragma once
// Particle dumps: the offending particles of a failed run, for diagnosis.
//
// dump file layout (format "inundate-dump-1"), written atomically (PATH.tmp, then renamed):
//   /   attributes: format = "inundate-dump-1" (string), reason (string), time (float64),
//       dimension (int32), particle_count (int64: particles in the whole run)
//       datasets, M = number of listed particles, row j = particle indices[j]:
//       index M int64 (index in the run's arrays; wall_ref values refer to these indices),
//       position M x 3 float64, velocity M x 3 float64, pressure M float64,
//       kind M uint8 (attribute kind_names), id M int64, normal M x 3 float64,
//       wall_ref M int32, body M int32
// plus a sidecar PATH with extension .xdmf that ParaView opens as one grid of M points.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "inundate/simulation/particles.hpp"

namespace inundate::sim::io {

inline constexpr const char* kDumpFormat = "inundate-dump-1";

// Throws std::runtime_error naming the file when an index is out of range or writing fails.
void write_particle_dump(const std::filesystem::path& path, const Particles& p, const std::vector<std::size_t>& indices,
                         double time, const std::string& reason);

}  // namespace inundate::sim::io
