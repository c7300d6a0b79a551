#pragma once
// Checkpoints: everything needed to resume a run bit for bit.
//
// checkpoint.h5 layout (format "inundate-checkpoint-1"):
//   /            attributes: format = "inundate-checkpoint-1" (string), dimension (int32),
//                particle_count (int64), scenario_hash (string)
//   /particles   position N x 3 float64, velocity N x 3 float64, pressure N float64,
//                kind N uint8 (attribute kind_names = "fluid,wall,dummy,body"), id N int64,
//                normal N x 3 float64, wall_ref N int32, body N int32
//   /state       attributes (RunState): time float64, step int64, dt float64,
//                snapshot_count int64, next_snapshot_time float64
//   /state/statistics  attributes (RunStatistics): steps int64, ppe_iterations_total int64,
//                ppe_iterations_max int64, ppe_residual_max float64, dt_min float64, dt_max float64,
//                volume_error_max float64, volume_error_last float64
//   /state/statistics/times  attributes (PhaseTimes, float64 seconds): neighbours, ppe_assembly,
//                ppe_solve, other, output
// All types are stored little-endian exactly as in memory, so values (infinity included) round-trip
// bitwise.
#include <filesystem>
#include <string>

#include "inundate/simulation/particles.hpp"
#include "inundate/simulation/run_state.hpp"

namespace inundate::sim::io {

inline constexpr const char* kCheckpointFormat = "inundate-checkpoint-1";

// Writes atomically: to PATH.tmp, closed and synced to disk, then renamed over `path`; a crash
// leaves the previous checkpoint intact. Throws std::runtime_error naming the file and operation.
void write_checkpoint(const std::filesystem::path& path, const Particles& p, const RunState& s,
                      const std::string& scenario_hash);

struct Checkpoint {
  Particles particles;
  RunState state;
  std::string scenario_hash;
};

// Restores what write_checkpoint wrote. Refuses (std::runtime_error naming the file and what is
// wrong) a file that is not HDF5, has another format attribute, or lacks or mistypes any field.
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace inundate::sim::io
