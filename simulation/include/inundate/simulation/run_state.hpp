#pragma once
// The state of a run beyond the particles: what a checkpoint must hold to resume bitwise.
#include <cstdint>
#include <limits>

namespace inundate::sim {

struct PhaseTimes {  // wall-clock seconds, accumulated; not part of the bitwise state
  double neighbours = 0.0;
  double ppe_assembly = 0.0;
  double ppe_solve = 0.0;
  double other = 0.0;
  double bodies = 0.0;  // rigid debris: fluid loads, added mass, ETI contacts, body particles (coupled_step)
  double output = 0.0;
};

struct RunStatistics {
  std::int64_t steps = 0;
  std::int64_t ppe_iterations_total = 0;
  std::int64_t ppe_iterations_max = 0;
  double ppe_residual_max = 0.0;  // largest final relative residual of any step
  double dt_min = std::numeric_limits<double>::infinity();
  double dt_max = 0.0;
  // Largest |n_i/n0 - 1| of interior (non-free-surface) fluid particles seen at any step.
  double volume_error_max = 0.0;
  double volume_error_last = 0.0;
  // Largest, over the steps, of the mean |n_i/n0 - 1| of interior fluid particles (the volume error).
  double volume_error_mean_max = 0.0;
  // Largest, over the steps, of StepReport::interior_volume_error (|Σ n0/n_i − N|/N of interior fluid).
  double interior_volume_error_max = 0.0;
  PhaseTimes times;
};

struct RunState {
  double time = 0.0;
  std::int64_t step = 0;
  double dt = 0.0;  // last time step taken (0 before the first)
  std::int64_t snapshot_count = 0;  // snapshots written so far
  double next_snapshot_time = 0.0;
  RunStatistics stats;
};

}  // namespace inundate::sim
