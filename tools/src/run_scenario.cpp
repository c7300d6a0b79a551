#include "inundate/tools/run_scenario.hpp"
#include "inundate/tools/usable_cpus.hpp"

#include <omp.h>

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/geometry/surface_mesh.hpp"
#include "inundate/tools/build_case.hpp"
#include "inundate/tools/building_impacts.hpp"
#include "inundate/tools/debris_setup.hpp"
#include "mesh_files.hpp"
#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/simulation/bodies/fluid_coupling.hpp"
#include "inundate/simulation/fields/max_fields.hpp"
#include "inundate/simulation/gauges.hpp"
#include "inundate/simulation/io/checkpoint.hpp"
#include "inundate/simulation/io/particle_dump.hpp"
#include "inundate/simulation/io/snapshot_file.hpp"
#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/simulation/neighbours.hpp"
#include "inundate/tools/gauge_log.hpp"
#include "inundate/tools/interrupt.hpp"
#include "inundate/tools/landing.hpp"
#include "inundate/tools/open_boundaries.hpp"
#include "inundate/tools/products.hpp"
#include "inundate/tools/scenario_hash.hpp"
#include "inundate/tools/solver_setup.hpp"
#include "inundate/tools/wave_makers.hpp"

namespace inundate::tools {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSnapshotSlack = 1e-12;  // s: a snapshot is due when time >= next - slack
constexpr double kEndFraction = 1e-12;    // the run ends when less than this fraction of the duration is left
// A stable time step below this fraction of the body-force limit 0.25 √(h/g) means the flow has diverged (at
// laboratory scale, h = 1 cm: particles faster than about 250 m/s); the run stops instead of crawling on.
constexpr double kCollapseFraction = 1e-3;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string g6(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// Adds the wall time of its scope to `seconds`.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& seconds) : seconds_(seconds), t0_(Clock::now()) {}
  ~ScopedTimer() { seconds_ += seconds_since(t0_); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& seconds_;
  Clock::time_point t0_;
};

struct OutputPaths {
  explicit OutputPaths(const fs::path& d)
      : dir(d),
        resolved(d / "scenario.resolved.yaml"),
        run_h5(d / "run.h5"),
        checkpoint(d / "checkpoint.h5"),
        gauges(d / "gauges.csv"),
        bodies(d / "bodies.csv"),
        impacts(d / "impacts.csv"),
        steps(d / "steps.csv"),
        summary(d / "summary.json"),
        failure_particles(d / "failure_particles.h5"),
        failure_state(d / "failure_state.h5") {}
  fs::path dir, resolved, run_h5, checkpoint, gauges, bodies, impacts, steps, summary, failure_particles, failure_state;
};

enum class Status { Completed, Failed, Interrupted };

// Columns of steps.csv after `time` (the time at the end of the step).
const std::vector<std::string>& step_columns() {
  static const std::vector<std::string> columns{"dt", "ppe_iterations", "ppe_residual", "ppe_unknowns",
                                                "free_surface", "volume_error_mean", "volume_error_max",
                                                "max_speed", "interior_volume_error", "collided"};
  return columns;
}

// Columns of bodies.csv after `time`: one row per body at each gauge sampling time (README, "bodies.csv").
const std::vector<std::string>& body_columns() {
  static const std::vector<std::string> columns{"body", "x",  "y",  "z",  "qw", "qx", "qy", "qz", "vx", "vy",
                                                "vz",   "wx", "wy", "wz", "fx", "fy", "fz", "jx", "jy", "jz"};
  return columns;
}

const char* status_name(Status s) {
  switch (s) {
    case Status::Completed: return "completed";
    case Status::Interrupted: return "interrupted";
    case Status::Failed: break;
  }
  return "failed";
}

class Run {
 public:
  Run(const scenarios::Scenario& scenario, const RunOptions& options)
      : scenario_(scenario),
        options_(options),
        paths_(options.out_dir),
        progress_(scenario.duration,
                  scenario.outputs.snapshot_interval > 0.0 ? scenario.outputs.snapshot_interval
                                                           : 0.1 * scenario.duration,
                  options.progress_bar, options.log) {}

  RunResult execute();

 private:
  void seed_and_build_solver();
  void start_fresh();
  void start_resumed();
  Status advance();
  void finish_completed();
  void finish_interrupted();
  void finish_failed(const sim::SimulationFailure& failure);
  void record_step(const sim::StepReport& report, double dt, bool shortened);
  void write_snapshot();
  void sample_gauges(const sim::NeighbourList& list);
  void fill_summary(Status status, const std::string& message);
  void collect_gauges(RunResult& result);
  void update_maps();
  void write_run_products();
  void checkpoint_now(const std::filesystem::path& path);
  sim::StepReport take_step(double dt);
  [[noreturn]] void fail_on_collapsed_time_step(double stable) const;
  void sample_bodies();
  void write_body_meshes();
  void checkpoint_before_landing();

  const scenarios::Scenario& scenario_;
  const RunOptions& options_;
  OutputPaths paths_;
  ProgressReporter progress_;
  Clock::time_point session_start_ = Clock::now();

  std::string hash_;
  geometry::SeedResult seed_;
  sim::Particles& particles_ = seed_.particles;
  sim::RunState state_;
  std::unique_ptr<sim::IsphSolver> solver_;
  std::vector<sim::forcing::Piston> pistons_;  // wave makers: moved by the run loop, a function of time
  sim::forcing::OpenBoundaries open_;          // inflow/outflow faces (none: empty)
  std::vector<double> resume_open_;            // their state at resume_point_
  std::unique_ptr<sim::GaugeSampler> sampler_;
  std::vector<std::string> gauge_names_;
  std::string pressure_solver_name_;
  std::optional<sim::io::SnapshotFile> snapshots_;
  GaugeLog gauges_;
  DebrisSetup debris_;   // rigid debris bodies (empty without debris nodes)
  sim::CoupledStepReport body_step_;  // of the last coupled step (fluid force, contact impulse per body)
  std::optional<sim::io::BodiesCheckpoint> resume_bodies_;  // the bodies at resume_point_
  GaugeLog bodies_log_;  // bodies.csv
  // impacts.csv: debris against buildings (3D scenes with both), every step with a contact.
  std::optional<BuildingLocator> buildings_hit_;
  GaugeLog impacts_log_;
  void record_impacts(double dt);
  void flush_body_logs() {
    if (!debris_.empty()) bodies_log_.flush();
    if (buildings_hit_) impacts_log_.flush();
  }
  GaugeLog steps_;  // steps.csv: one row per step (time step, PPE iterations and residual, volume error)
  double last_snapshot_time_ = kNaN;
  double dt_floor_ = 0.0;  // kCollapseFraction of the body-force limit; 0 without gravity
  // The state before the step that was shortened to land on the duration: the checkpoint at the end.
  std::optional<std::pair<sim::Particles, sim::RunState>> resume_point_;
  bool resumed_ = false;
  double resumed_from_time_ = 0.0;
  std::int64_t resumed_from_step_ = 0;
  double previous_sessions_ = 0.0;  // phase times restored from the checkpoint
  bool outputs_started_ = false;
  RunSummary summary_;
  sim::io::Checkpoint checkpoint_;  // the one resumed from (particles moved out)
  sim::fields::MaxFields maps_;     // inundation maps (products.hpp)
  std::optional<sim::fields::MaxFieldsState> resume_maps_;  // the maps at resume_point_
};

RunResult Run::execute() {
  RunResult result;
  InterruptGuard interrupt_guard;
  try {
    hash_ = scenario_hash(scenario_);
    omp_set_num_threads(options_.threads > 0 ? options_.threads : default_threads());
    if (options_.resume) {
      start_resumed();
    } else {
      start_fresh();
    }

    progress_.start(state_.time);
    Status status = Status::Completed;
    try {
      status = advance();
    } catch (const sim::SimulationFailure& failure) {
      status = Status::Failed;
      finish_failed(failure);
    }
    if (status == Status::Completed) finish_completed();
    if (status == Status::Interrupted) finish_interrupted();
    if (snapshots_) {
      ScopedTimer timer(state_.stats.times.output);
      snapshots_->close();
    }

    const std::string message = summary_.message;  // set by finish_failed / finish_interrupted
    fill_summary(status, message);
    write_summary(paths_.summary, summary_);
    progress_.print_summary(summary_);
    result.exit_code = status == Status::Completed ? kExitCompleted
                       : status == Status::Failed  ? kExitFailed
                                                   : kExitInterrupted;
    result.message = message;
  } catch (const std::exception& e) {
    progress_.finish();
    result.exit_code = kExitError;
    result.message = e.what();
    if (outputs_started_) {
      try {
        fill_summary(Status::Failed, result.message);
        write_summary(paths_.summary, summary_);
      } catch (const std::exception&) {
        // The summary is best effort here: the disk may be full.
      }
    }
  } catch (...) {
    progress_.finish();
    result.exit_code = kExitError;
    result.message = "unknown error";
  }
  result.summary = summary_;
  if (outputs_started_) collect_gauges(result);
  return result;
}

void Run::seed_and_build_solver() {
  CaseBuildOptions case_options;
  case_options.log = [this](std::string line) {
    if (line.rfind("warning: ", 0) == 0) progress_.warn(line.substr(9)); else progress_.info(line);
  };
  PreparedCase prepared = prepare_case(scenario_, paths_.dir, case_options);
  for (const std::string& line : describe_case(prepared)) progress_.info(line);
  seed_ = std::move(prepared.seed);
  const sim::IsphConfig config = make_isph_config(scenario_, seed_);
  auto pressure_solver = sim::make_pressure_solver(sim::PressureSolverType::TwoLevelConjugateGradient);
  pressure_solver_name_ = pressure_solver->name();
  solver_ = std::make_unique<sim::IsphSolver>(config, std::move(pressure_solver));
  scenarios::Scenario with_node_gauges = scenario_;
  for (const auto& g : seed_.gauges) with_node_gauges.outputs.gauges.push_back(g);
  auto gauges = make_gauges(with_node_gauges);
  // Depth gauges stand on the case's ground grid; without one (analytic scenes) their position's vertical
  // coordinate is the bed.
  sim::fields::GroundSamples ground{seed_.ground.x0, seed_.ground.y0, seed_.ground.cell, seed_.ground.nx,
                                    seed_.ground.ny, &seed_.ground.z};
  const int vertical = scenario_.dimension - 1;
  for (auto& g : gauges)
    if (g.kind == sim::GaugeKind::Depth)
      g.bed = seed_.ground.empty() ? g.position[vertical]
                                   : sim::fields::sample_ground(ground, g.position.x,
                                                                scenario_.dimension == 3 ? g.position.y : 0.0);
  sampler_ = std::make_unique<sim::GaugeSampler>(std::move(gauges), solver_->kernel(), scenario_.dx);
  const double g = sim::norm(config.gravity);
  dt_floor_ = g > 0.0 ? kCollapseFraction * 0.25 * std::sqrt(solver_->kernel().h() / g) : 0.0;
  gauge_names_ = sampler_->column_names(scenario_.dimension);
  // From the seeded (unmoved) particles, also when resuming: the plate's rest positions come from here.
  pistons_ = make_pistons(scenario_, seed_, [this](const std::string& line) { progress_.info(line); });
  open_ = make_open_boundaries(scenario_, seed_, [this](const std::string& line) { progress_.info(line); });
  // Bodies from the freshly seeded case (also on resume: their body-frame particle positions are those of
  // the case, so a resumed run moves them bitwise as the uninterrupted one).
  debris_ = make_debris_setup(scenario_, particles_);
  if (!debris_.empty()) {
    sim::update_body_particles(debris_.system->bodies(), debris_.frames, particles_);
    if (scenario_.solver.collision_distance == 0.0 && debris_.drag.size() < debris_.system->bodies().size())
      progress_.warn("the scenario has debris bodies and solver.collision_distance is 0: flows with debris were "
                     "validated with 0.8 (README, Debris bodies); without it a dam break carrying boxes diverged");
    // Contact points lie midway between the surfaces, within a spacing of the buildings' outer faces.
    if (scenario_.dimension == 3 && !seed_.buildings.empty()) buildings_hit_.emplace(seed_.buildings, 2.0 * scenario_.dx);
  }
}

sim::StepReport Run::take_step(double dt) {
  if (debris_.empty()) return solver_->step(particles_, dt, state_.step, state_.stats.times);
  body_step_ = sim::coupled_step(*solver_, particles_, *debris_.system, debris_.frames, debris_.statics, debris_.added_mass, debris_.drag, dt,
                                 state_.step,
                                 state_.stats.times);
  return body_step_.fluid;
}

// A diverged flow: the stable time step collapsed (a particle thousands of times faster than gravity waves).
void Run::fail_on_collapsed_time_step(double stable) const {
  std::size_t fastest = 0;
  double speed2 = -1.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (particles_.kind[i] == sim::Kind::Wall || particles_.kind[i] == sim::Kind::Dummy) continue;
    const double s2 = sim::norm2(particles_.velocity[i]);
    if (s2 > speed2) {
      speed2 = s2;
      fastest = i;
    }
  }
  const sim::Vec3& x = particles_.position[fastest];
  throw sim::SimulationFailure(
      "the flow diverged: the stable time step fell to " + g6(stable) + " s, below " + g6(kCollapseFraction) +
          " of the body-force limit (" + g6(dt_floor_ / kCollapseFraction) + " s); the fastest particle (id " +
          std::to_string(particles_.id[fastest]) + ", " + std::string(sim::kind_name(particles_.kind[fastest])) +
          ", at " + g6(x.x) + ", " + g6(x.y) + ", " + g6(x.z) + ") moves at " + g6(std::sqrt(std::max(speed2, 0.0))) +
          " m/s",
      {fastest});
}

// One row per body: pose, velocities, the fluid force and the contact impulse of the last step.
void Run::sample_bodies() {
  if (debris_.empty()) return;
  const auto& bodies = debris_.system->bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const sim::RigidBody& r = bodies[b];
    const sim::Vec3 f = b < body_step_.loads.force.size() ? body_step_.loads.force[b] : sim::Vec3{};
    const sim::Vec3 j = b < body_step_.contact_impulse.size() ? body_step_.contact_impulse[b] : sim::Vec3{};
    bodies_log_.append(state_.time, {static_cast<double>(b), r.position.x, r.position.y, r.position.z, r.orientation.w,
                                     r.orientation.x, r.orientation.y, r.orientation.z, r.velocity.x, r.velocity.y,
                                     r.velocity.z, r.angular_velocity.x, r.angular_velocity.y, r.angular_velocity.z,
                                     f.x, f.y, f.z, j.x, j.y, j.z});
  }
}

void Run::record_impacts(double dt) {
  if (!buildings_hit_) return;
  for (const BuildingImpact& hit : building_impacts(*debris_.system, *buildings_hit_, dt))
    impacts_log_.append(state_.time, {static_cast<double>(hit.building), static_cast<double>(hit.body), hit.force.x,
                                      hit.force.y, hit.force.z, hit.impulse});
}

// bodies/bodies_NNNNNN.ply (+ .obj): every body's outline at its pose, one mesh per snapshot.
void Run::write_body_meshes() {
  if (debris_.empty()) return;
  geometry::SurfaceMesh mesh;
  const auto& bodies = debris_.system->bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (const sim::Vec3& v : debris_.mesh_vertices[b]) {
      const sim::Vec3 w = bodies[b].to_world(v);
      mesh.vertices.push_back({static_cast<float>(w.x), static_cast<float>(w.y), static_cast<float>(w.z)});
    }
    for (const auto& t : debris_.mesh_triangles[b]) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  char name[32];
  std::snprintf(name, sizeof name, "bodies_%06lld", static_cast<long long>(state_.snapshot_count));
  write_mesh_files(paths_.dir / "bodies" / name, mesh, seed_.crs_wkt, seed_.origin);
}

void Run::start_fresh() {
  seed_and_build_solver();
  fs::create_directories(paths_.dir);
  // Files of an earlier run in the same directory would contradict this one.
  for (const fs::path& stale : {paths_.checkpoint, paths_.failure_particles, paths_.failure_state,
                                fs::path(paths_.failure_particles).replace_extension(".xdmf")}) {
    std::error_code ec;
    fs::remove(stale, ec);
  }
  state_ = sim::RunState{};
  for (const sim::forcing::Piston& piston : pistons_) piston.place(particles_, state_.time);
  if (!open_.empty()) open_.attach(particles_, state_.time);
  const double si = scenario_.outputs.snapshot_interval;
  state_.next_snapshot_time = si > 0.0 ? si : kInf;
  maps_ = make_max_fields(scenario_, seed_);
  maps_.update(particles_, state_.time);  // the initial state: wet cells arrive at t = 0

  outputs_started_ = true;
  ScopedTimer timer(state_.stats.times.output);
  write_file_atomically(paths_.resolved, scenarios::to_yaml(scenario_));
  if (scenario_.outputs.surface_meshes && scenario_.dimension == 3 && (!seed_.ground.empty() || !seed_.buildings.empty()))
    write_mesh_files(paths_.dir / "context", geometry::context_mesh(seed_.ground, seed_.buildings), seed_.crs_wkt,
                     seed_.origin);
  snapshots_.emplace(paths_.run_h5, 0);
  write_snapshot();
  gauges_ = GaugeLog::create(paths_.gauges, gauge_names_);
  steps_ = GaugeLog::create(paths_.steps, step_columns());
  if (!debris_.empty()) {
    bodies_log_ = GaugeLog::create(paths_.bodies, body_columns());
    sample_bodies();
  }
  if (buildings_hit_) impacts_log_ = GaugeLog::create(paths_.impacts, impact_columns());
  // No step yet, so no neighbour list from the solver: build one of the initial positions.
  const double support = solver_->kernel().support();
  sim::NeighbourList list;
  const sim::CellGrid grid = sim::build_cell_grid(particles_.position, support, scenario_.dimension);
  sim::build_neighbour_list(particles_.position, grid, support, scenario_.dimension, list);
  sample_gauges(list);

  const int threads = omp_get_max_threads();
  progress_.info(scenario_.name + ": " + std::to_string(scenario_.dimension) + "D, " +
                 std::to_string(particles_.size()) + " particles (" +
                 std::to_string(particles_.count(sim::Kind::Fluid)) + " fluid, " +
                 std::to_string(particles_.count(sim::Kind::Wall)) + " wall, " +
                 std::to_string(particles_.count(sim::Kind::Dummy)) + " dummy), dx " + g6(scenario_.dx) +
                 " m, duration " + g6(scenario_.duration) + " s, " + std::to_string(threads) + " thread" +
                 (threads == 1 ? "" : "s") + "; outputs in " + paths_.dir.string());
}

void Run::start_resumed() {
  // Everything that can refuse the resume comes before anything is written.
  if (!fs::exists(paths_.checkpoint))
    throw std::runtime_error("no checkpoint.h5 in " + paths_.dir.string() + " to resume from");
  checkpoint_ = sim::io::read_checkpoint(paths_.checkpoint);
  if (checkpoint_.scenario_hash != hash_)
    throw std::runtime_error("cannot resume from " + paths_.checkpoint.string() + ": it was written for scenario hash " +
                             checkpoint_.scenario_hash + " but this scenario has hash " + hash_ +
                             ": the physics changed (on --resume only the duration and outputs may change); "
                             "run without --resume to start afresh");
  seed_and_build_solver();
  // With open boundaries the particle count changes as water enters and leaves.
  if ((open_.empty() && checkpoint_.particles.size() != particles_.size()) ||
      checkpoint_.particles.dimension != scenario_.dimension)
    throw std::runtime_error("cannot resume from " + paths_.checkpoint.string() + ": it holds " +
                             std::to_string(checkpoint_.particles.size()) + " particles in " +
                             std::to_string(checkpoint_.particles.dimension) + "D, the scenario seeds " +
                             std::to_string(particles_.size()) + " in " + std::to_string(scenario_.dimension) + "D");
  particles_ = std::move(checkpoint_.particles);
  state_ = checkpoint_.state;
  if (!open_.empty()) {
    if (!checkpoint_.open_boundaries)
      throw std::runtime_error("cannot resume from " + paths_.checkpoint.string() +
                               ": it holds no open-boundary state (/open_boundaries)");
    try {
      open_.restore(*checkpoint_.open_boundaries);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("cannot resume from " + paths_.checkpoint.string() + ": " + e.what());
    }
  }
  if (!debris_.empty()) {
    if (!checkpoint_.bodies)
      throw std::runtime_error("cannot resume from " + paths_.checkpoint.string() + ": it holds no body state (/bodies)");
    restore_bodies(debris_, *checkpoint_.bodies, paths_.checkpoint.string());
  }
  {
    sim::fields::MaxFields configured = make_max_fields(scenario_, seed_);
    if (checkpoint_.fields) {
      const sim::fields::MaxFieldsState& c = *checkpoint_.fields;
      const sim::fields::MaxFieldsState& n = configured.state();
      if (c.grid.x0 != n.grid.x0 || c.grid.y0 != n.grid.y0 || c.grid.cell != n.grid.cell || c.grid.nx != n.grid.nx ||
          c.grid.ny != n.grid.ny || c.threshold != n.threshold)
        progress_.warn("outputs.maps differ from those of the checkpoint: the maps keep the checkpoint's grid (cell " +
                       g6(c.grid.cell) + " m) and arrival threshold (" + g6(c.threshold) + " m)");
      maps_ = sim::fields::MaxFields(std::move(*checkpoint_.fields));
      checkpoint_.fields.reset();
    } else {
      progress_.warn(paths_.checkpoint.string() + " holds no inundation maps: they start at t=" + g6(state_.time) + " s");
      maps_ = std::move(configured);
      maps_.update(particles_, state_.time);
    }
  }
  resumed_ = true;
  resumed_from_time_ = state_.time;
  resumed_from_step_ = state_.step;
  const sim::PhaseTimes& t = state_.stats.times;
  previous_sessions_ = t.neighbours + t.ppe_assembly + t.ppe_solve + t.other + t.bodies + t.output;

  bool gauges_created = false;
  std::size_t gauges_dropped = 0;
  {
    ScopedTimer timer(state_.stats.times.output);
    gauges_ = GaugeLog::resume(paths_.gauges, gauge_names_, state_.time, gauges_created, gauges_dropped);
    bool steps_created = false;
    std::size_t steps_dropped = 0;
    steps_ = GaugeLog::resume(paths_.steps, step_columns(), state_.time, steps_created, steps_dropped);
    if (!debris_.empty()) {
      bool bodies_created = false;
      std::size_t bodies_dropped = 0;
      bodies_log_ = GaugeLog::resume(paths_.bodies, body_columns(), state_.time, bodies_created, bodies_dropped);
    }
    if (buildings_hit_) {
      bool impacts_created = false;
      std::size_t impacts_dropped = 0;
      impacts_log_ = GaugeLog::resume(paths_.impacts, impact_columns(), state_.time, impacts_created, impacts_dropped);
    }
    outputs_started_ = true;
    snapshots_.emplace(paths_.run_h5, state_.snapshot_count);
    write_file_atomically(paths_.resolved, scenarios::to_yaml(scenario_));
  if (scenario_.outputs.surface_meshes && scenario_.dimension == 3 && (!seed_.ground.empty() || !seed_.buildings.empty()))
    write_mesh_files(paths_.dir / "context", geometry::context_mesh(seed_.ground, seed_.buildings), seed_.crs_wkt,
                     seed_.origin);
  }
  if (!snapshots_->snapshots().empty() && snapshots_->snapshots().back().index == state_.snapshot_count - 1)
    last_snapshot_time_ = snapshots_->snapshots().back().time;

  // Another snapshot interval than before: the next snapshot is the next multiple of the new one.
  const double si = scenario_.outputs.snapshot_interval;
  double& next = state_.next_snapshot_time;
  if (!(si > 0.0)) {
    next = kInf;
  } else if (!(next > state_.time - kSnapshotSlack && next <= state_.time + si * (1.0 + 1e-9) + kSnapshotSlack)) {
    next = si * (std::floor((state_.time + kSnapshotSlack) / si) + 1.0);
  }

  progress_.info("resuming " + scenario_.name + " from " + paths_.checkpoint.string() + " at t=" + g6(state_.time) +
                 " s, step " + std::to_string(state_.step) + ", to t=" + g6(scenario_.duration) + " s on " +
                 std::to_string(omp_get_max_threads()) + " thread(s)");
  if (gauges_created)
    progress_.warn(paths_.gauges.string() + " was missing: started a new one, without the rows before t=" +
                   g6(state_.time) + " s");
  else if (gauges_dropped > 0)
    progress_.info("dropped " + std::to_string(gauges_dropped) + " row(s) after t=" + g6(state_.time) + " s from " +
                   paths_.gauges.string());
  if (state_.time >= scenario_.duration * (1.0 - kEndFraction))
    progress_.warn("the checkpoint is at t=" + g6(state_.time) + " s, not before the duration " +
                   g6(scenario_.duration) + " s: nothing to do");
}

Status Run::advance() {
  const double duration = scenario_.duration;
  const double gi = scenario_.outputs.gauge_interval;
  const double si = scenario_.outputs.snapshot_interval;
  const int ci = scenario_.outputs.checkpoint_interval;
  while (true) {
    const double remaining = duration - state_.time;
    if (remaining < kEndFraction * duration) return Status::Completed;
    if (interrupt_requested()) return Status::Interrupted;

    const double stable =
        debris_.empty() ? solver_->stable_time_step(particles_) : sim::coupled_time_step(*solver_, particles_);
    if (!(stable > 0.0) || !std::isfinite(stable))
      throw sim::SimulationFailure("the stable time step is " + g6(stable) + " s (expected a positive number)", {});
    if (stable < dt_floor_) fail_on_collapsed_time_step(stable);
    // The run lands on `duration` in equal steps, without a short one (landing.hpp).
    const LandingStep landing = landing_time_step(remaining, stable);
    const bool last = landing.last, ending = landing.landing;
    const double dt = landing.dt;
    // A longer run would not take these end steps: the final checkpoint is the state before the first of them.
    if (ending && !resume_point_) {
      resume_point_.emplace(particles_, state_);
      resume_maps_ = maps_.state();
      if (!debris_.empty()) resume_bodies_ = body_checkpoint(debris_);
      resume_open_ = open_.state();
    }

    // Wave makers: the plate at X(tⁿ) moving at the step's mean velocity (forcing/piston.hpp), so that the
    // PPE's wall condition sees the plate's motion over this step.
    for (const sim::forcing::Piston& piston : pistons_) piston.move_for_step(particles_, state_.time, dt);
    if (!open_.empty()) open_.prepare_step(particles_, state_.time, dt);
    const sim::StepReport report = take_step(dt);
    if (!open_.empty()) open_.finish_step(particles_, state_.time, dt);
    const double previous_time = state_.time;
    state_.time = last ? duration : state_.time + dt;
    for (const sim::forcing::Piston& piston : pistons_) piston.place(particles_, state_.time);
    ++state_.step;
    state_.dt = dt;
    record_step(report, dt, dt < stable);
    if (last || state_.step % scenario_.outputs.maps.interval_steps == 0) update_maps();
    steps_.append(state_.time, {dt, static_cast<double>(report.ppe_iterations), report.ppe_residual,
                                static_cast<double>(report.ppe_unknowns), static_cast<double>(report.free_surface),
                                report.volume_error_mean, report.volume_error, report.max_speed,
                                report.interior_volume_error, static_cast<double>(report.collided)});
    record_impacts(dt);

    {
      ScopedTimer timer(state_.stats.times.output);
      // Decided from the times alone (no counters), so that a resumed run samples at the same steps.
      if (gi <= 0.0 || std::floor(state_.time / gi) > std::floor(previous_time / gi)) {
        sample_gauges(solver_->neighbours());
        sample_bodies();
      }
      if (si > 0.0 && state_.time >= state_.next_snapshot_time - kSnapshotSlack) {
        write_snapshot();
        while (state_.next_snapshot_time <= state_.time + kSnapshotSlack) state_.next_snapshot_time += si;
      }
      if (!ending && ci > 0 && state_.step % ci == 0) {
        gauges_.flush();
        steps_.flush();
        flush_body_logs();
        checkpoint_now(paths_.checkpoint);
      }
    }
    progress_.update({state_.time, state_.step, dt, report.ppe_iterations});
  }
}

void Run::record_step(const sim::StepReport& report, double dt, bool shortened) {
  sim::RunStatistics& s = state_.stats;
  ++s.steps;
  s.ppe_iterations_total += report.ppe_iterations;
  s.ppe_iterations_max = std::max<std::int64_t>(s.ppe_iterations_max, report.ppe_iterations);
  s.ppe_residual_max = std::max(s.ppe_residual_max, report.ppe_residual);
  if (!shortened) {  // the last step, cut to land on the duration, says nothing about stability
    s.dt_min = std::min(s.dt_min, dt);
    s.dt_max = std::max(s.dt_max, dt);
  }
  s.volume_error_max = std::max(s.volume_error_max, report.volume_error);
  s.volume_error_last = report.volume_error;
  s.volume_error_mean_max = std::max(s.volume_error_mean_max, report.volume_error_mean);
  s.interior_volume_error_max = std::max(s.interior_volume_error_max, report.interior_volume_error);
}

void Run::write_snapshot() {
  if (scenario_.outputs.surface_meshes && scenario_.dimension == 3) {
    char name[32];
    std::snprintf(name, sizeof name, "surface_%06lld", static_cast<long long>(state_.snapshot_count));
    write_mesh_files(paths_.dir / "surface" / name, geometry::fluid_surface(particles_, scenario_.dx), seed_.crs_wkt,
                     seed_.origin);
  }
  write_body_meshes();
  std::vector<double> bodies;
  if (!debris_.empty()) bodies = body_checkpoint(debris_).state;
  snapshots_->write(particles_, state_.time, state_.snapshot_count, bodies.empty() ? nullptr : &bodies);
  ++state_.snapshot_count;
  last_snapshot_time_ = state_.time;
}

void Run::sample_gauges(const sim::NeighbourList& list) {
  gauges_.append(state_.time, sampler_->sample(particles_, list));
}

void Run::finish_completed() {
  ScopedTimer timer(state_.stats.times.output);
  if (!(last_snapshot_time_ == state_.time)) write_snapshot();
  gauges_.flush();
  steps_.flush();
  flush_body_logs();
  checkpoint_before_landing();
  write_run_products();
}

// Once the run is landing on its duration, the checkpoint is the state before the landing steps: a longer run,
// or this one resumed, takes the steps a straight run would (landing.hpp).
void Run::checkpoint_before_landing() {
  if (resume_point_)
    sim::io::write_checkpoint(paths_.checkpoint, resume_point_->first, resume_point_->second, hash_,
                              resume_maps_ ? &*resume_maps_ : nullptr, &maps_.state(),
                              resume_bodies_ ? &*resume_bodies_ : nullptr, open_.empty() ? nullptr : &resume_open_);
  else
    checkpoint_now(paths_.checkpoint);
}

void Run::checkpoint_now(const fs::path& path) {
  std::optional<sim::io::BodiesCheckpoint> bodies;
  if (!debris_.empty()) bodies = body_checkpoint(debris_);
  const std::vector<double> open = open_.state();
  sim::io::write_checkpoint(path, particles_, state_, hash_, &maps_.state(), nullptr, bodies ? &*bodies : nullptr,
                            open_.empty() ? nullptr : &open);
}

void Run::update_maps() {
  ScopedTimer timer(state_.stats.times.other);
  maps_.update(particles_, state_.time);
}

// Products are outputs like the others, but a failure to write them does not undo the run: a warning.
void Run::write_run_products() {
  try {
    ProductInputs inputs{maps_.state(), seed_.crs_wkt, seed_.origin, seed_.buildings, {}, {}, {}};
    if (buildings_hit_) {
      impacts_log_.flush();
      read_impact_totals(paths_.impacts, seed_.buildings.size(), inputs);
    }
    if (!debris_.empty()) {
      flush_body_logs();
      inputs.tracks = read_debris_tracks(paths_.bodies);
    }
    const std::vector<fs::path> files = write_products(paths_.dir, inputs);
    std::string names;
    for (const fs::path& f : files) names += (names.empty() ? "" : ", ") + f.filename().string();
    progress_.info("inundation products: " + names);
  } catch (const std::exception& e) {
    progress_.warn(std::string("could not write the inundation products: ") + e.what());
  }
}

void Run::finish_interrupted() {
  {
    ScopedTimer timer(state_.stats.times.output);
    gauges_.flush();
    steps_.flush();
    flush_body_logs();
    checkpoint_before_landing();
    write_run_products();
  }
  const int sig = interrupt_signal();
  summary_.message = std::string("interrupted") + (sig == SIGTERM ? " by SIGTERM" : sig == SIGINT ? " by SIGINT" : "") +
                     " at t=" + g6(state_.time) + " s, step " + std::to_string(state_.step) + "; " +
                     paths_.checkpoint.string() + " written" +
                     (resume_point_ ? " (the state at t=" + g6(resume_point_->second.time) + " s, before the last steps)"
                                    : std::string()) +
                     ": continue with --resume";
  progress_.warn(summary_.message);
}

void Run::finish_failed(const sim::SimulationFailure& failure) {
  // The solver left the particles as they were before the failing step: the last good state.
  std::string message = "simulation failed at t=" + g6(state_.time) + " s, step " + std::to_string(state_.step) +
                        ": " + failure.what();
  std::string files;
  {
    ScopedTimer timer(state_.stats.times.output);
    try {
      sim::io::write_particle_dump(paths_.failure_particles, particles_, failure.offending(), state_.time,
                                   failure.what());
      summary_.failure_particles_file = paths_.failure_particles.filename().string();
      summary_.offending_particles = static_cast<std::int64_t>(failure.offending().size());
      files += "; offending particles (" + std::to_string(failure.offending().size()) + ") in " +
               paths_.failure_particles.string();
    } catch (const std::exception& e) {
      files += "; could not write the offending particles: " + std::string(e.what());
    }
    try {
      if (!(last_snapshot_time_ == state_.time)) write_snapshot();
    } catch (const std::exception& e) {
      files += "; could not write the last good state to run.h5: " + std::string(e.what());
    }
    try {
      checkpoint_now(paths_.failure_state);
      summary_.failure_state_file = paths_.failure_state.filename().string();
      files += ", last good state in " + paths_.failure_state.string();
    } catch (const std::exception& e) {
      files += "; could not write the last good state: " + std::string(e.what());
    }
    try {
      gauges_.flush();
      steps_.flush();
      flush_body_logs();
    } catch (const std::exception& e) {
      files += "; " + std::string(e.what());
    }
  }
  summary_.message = message + files;
  progress_.error(summary_.message);
}

void Run::fill_summary(Status status, const std::string& message) {
  RunSummary& s = summary_;
  s.scenario = scenario_.name;
  s.scenario_file = scenario_.source_file;
  s.scenario_hash = hash_;
  s.status = status_name(status);
  s.message = message;
  s.dimension = scenario_.dimension;
  s.duration = scenario_.duration;
  s.simulated_time = state_.time;
  s.steps = state_.step;
  s.resumed = resumed_;
  s.resumed_from_time = resumed_from_time_;
  s.resumed_from_step = resumed_from_step_;
  s.threads = omp_get_max_threads();
  s.pressure_solver = pressure_solver_name_;
  s.particles_total = static_cast<std::int64_t>(particles_.size());
  s.fluid = static_cast<std::int64_t>(particles_.count(sim::Kind::Fluid));
  s.wall = static_cast<std::int64_t>(particles_.count(sim::Kind::Wall));
  s.dummy = static_cast<std::int64_t>(particles_.count(sim::Kind::Dummy));
  s.body = static_cast<std::int64_t>(particles_.count(sim::Kind::Body));
  s.open = static_cast<std::int64_t>(particles_.count(sim::Kind::Open));
  s.open_faces = static_cast<int>(open_.size());
  s.open_inserted = open_.inserted();
  s.open_removed = open_.removed();
  const sim::RunStatistics& st = state_.stats;
  s.times = st.times;
  s.wall_time_session = seconds_since(session_start_);
  s.wall_time_total = previous_sessions_ + s.wall_time_session;
  s.ppe_iterations_mean = st.steps > 0 ? static_cast<double>(st.ppe_iterations_total) / st.steps : kNaN;
  s.ppe_iterations_max = st.ppe_iterations_max;
  s.ppe_residual_max = st.ppe_residual_max;
  if (st.dt_max > 0.0) {
    s.dt_min = st.dt_min;
    s.dt_max = st.dt_max;
  } else {  // only the shortened last step (or none)
    s.dt_min = s.dt_max = st.steps > 0 ? state_.dt : kNaN;
  }
  s.volume_error_max = st.volume_error_max;
  s.volume_error_final = st.volume_error_last;
  s.volume_error_mean_max = st.volume_error_mean_max;
  s.interior_volume_error_max = st.interior_volume_error_max;
  std::error_code ec;
  const fs::path absolute = fs::absolute(paths_.dir, ec);
  s.out_dir = (ec ? paths_.dir : absolute).lexically_normal().string();
  s.snapshots = state_.snapshot_count;
  s.checkpoint_written = fs::exists(paths_.checkpoint, ec);
}

void Run::collect_gauges(RunResult& result) {
  try {
    GaugeTable table = read_gauge_table(paths_.gauges);
    result.gauge_names = std::move(table.names);
    result.gauge_rows = std::move(table.rows);
  } catch (const std::exception& e) {
    if (result.exit_code != kExitError) progress_.warn(e.what());
  }
}

}  // namespace

RunResult run_scenario(const scenarios::Scenario& scenario, const RunOptions& options) {
  try {
    Run run(scenario, options);
    return run.execute();
  } catch (const std::exception& e) {
    RunResult result;
    result.exit_code = kExitError;
    result.message = e.what();
    return result;
  } catch (...) {
    RunResult result;
    result.exit_code = kExitError;
    result.message = "unknown error";
    return result;
  }
}

}  // namespace inundate::tools
