#pragma once
// Checkpoints: everything needed to resume a run bit for bit.
//
// checkpoint.h5 layout (format "inundate-checkpoint-1"):
//   /            attributes: format = "inundate-checkpoint-1" (string), dimension (int32),
//                particle_count (int64), scenario_hash (string)
//   /particles   position N x 3 float64, velocity N x 3 float64, pressure N float64,
//                kind N uint8 (attribute kind_names = "fluid,wall,dummy,body,open"), id N int64,
//                normal N x 3 float64, wall_ref N int32, body N int32
//   /state       attributes (RunState): time float64, step int64, dt float64,
//                snapshot_count int64, next_snapshot_time float64
//   /state/statistics  attributes (RunStatistics): steps int64, ppe_iterations_total int64,
//                ppe_iterations_max int64, ppe_residual_max float64, dt_min float64, dt_max float64,
//                volume_error_max float64, volume_error_last float64
//   /state/statistics/times  attributes (PhaseTimes, float64 seconds): neighbours, ppe_assembly,
//                ppe_solve, other, output, bodies (absent in older checkpoints: 0)
//   /fields      (inundation maps, fields/max_fields.hpp; only when the run keeps them) attributes:
//                dimension int32, dx, threshold, last_update_time float64, updates int64, x0, y0, cell
//                float64, nx, ny int32; datasets (ny x nx, row 0 south): ground, depth_max, speed_max,
//                momentum_flux_max, arrival_time, duration float64, building uint8
//   /fields_end  (same layout) at the end of a completed run whose last step(s) were shortened: the
//                maps at the end, while /fields goes with the resume point (the state before them)
//   /bodies      (rigid debris bodies; only when the run has them) attributes: count int64, contacts int64;
//                datasets: state count x 13 float64 (position x y z, orientation w x y z, velocity x y z,
//                angular velocity x y z), coupling count x 6 float64 (AddedMassState: acceleration, angular
//                acceleration of the last kick), contact_memory contacts x 12 float64 (BodySystem::contact_memory;
//                absent when contacts = 0)
//   /open_boundaries  (inflow/outflow faces; only when the run has them) attribute count int64; dataset state
//                count float64 (forcing::OpenBoundaries::state(): next particle id, then per face the slab offset,
//                particles inserted, particles removed). The particle count changes during such a run.
// All types are stored little-endian exactly as in memory, so values (infinity included) round-trip
// bitwise.
#include <filesystem>
#include <string>

#include <optional>
#include <vector>

#include "inundate/simulation/fields/max_fields.hpp"
#include "inundate/simulation/particles.hpp"
#include "inundate/simulation/run_state.hpp"

namespace inundate::sim::io {

// The rigid bodies' state in a checkpoint (13 numbers per body, see the layout above).
struct BodiesCheckpoint {
  std::vector<double> state;
  std::vector<double> contact_memory;
  std::vector<double> coupling;  // 6 per body: the added-mass state (last kick's acceleration, angular acceleration)
};

inline constexpr const char* kCheckpointFormat = "inundate-checkpoint-1";

// Writes atomically: to PATH.tmp, closed and synced to disk, then renamed over `path`; a crash
// leaves the previous checkpoint intact. Throws std::runtime_error naming the file and operation.
// `fields`, `fields_end`: written as /fields and /fields_end when given.
void write_checkpoint(const std::filesystem::path& path, const Particles& p, const RunState& s,
                      const std::string& scenario_hash, const fields::MaxFieldsState* fields = nullptr,
                      const fields::MaxFieldsState* fields_end = nullptr, const BodiesCheckpoint* bodies = nullptr,
                      const std::vector<double>* open_boundaries = nullptr);

struct Checkpoint {
  Particles particles;
  RunState state;
  std::string scenario_hash;
  std::optional<fields::MaxFieldsState> fields, fields_end;
  std::optional<BodiesCheckpoint> bodies;
  std::optional<std::vector<double>> open_boundaries;
};

struct CheckpointFields {
  std::optional<fields::MaxFieldsState> fields, fields_end;
  double time = 0;
  std::int64_t step = 0;
};
// Only the maps (and the time) of a checkpoint: `inundate products`. Same refusals as read_checkpoint.
CheckpointFields read_checkpoint_fields(const std::filesystem::path& path);

// Restores what write_checkpoint wrote. Refuses (std::runtime_error naming the file and what is
// wrong) a file that is not HDF5, has another format attribute, or lacks or mistypes any field.
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace inundate::sim::io
