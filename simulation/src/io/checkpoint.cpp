#include "inundate/simulation/io/checkpoint.hpp"

#include <system_error>

#include "atomic_file.hpp"
#include "h5_util.hpp"
#include "particle_fields.hpp"

namespace inundate::sim::io {

using namespace detail;

namespace {

H5Handle create_group(hid_t loc, const char* name, const std::string& file, const std::string& where) {
  return check_group(H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file, "creating " + where);
}

H5Handle open_group(hid_t loc, const char* name, const std::string& file, const std::string& where) {
  if (!has_link(loc, name)) refuse(file, "missing group " + where);
  return check_group(H5Gopen2(loc, name, H5P_DEFAULT), file, "opening " + where);
}

void write_state(hid_t root, const RunState& s, const std::string& file) {
  H5Handle state = create_group(root, "state", file, "/state");
  write_attribute<double>(state.get(), "time", s.time, file, "/state");
  write_attribute<std::int64_t>(state.get(), "step", s.step, file, "/state");
  write_attribute<double>(state.get(), "dt", s.dt, file, "/state");
  write_attribute<std::int64_t>(state.get(), "snapshot_count", s.snapshot_count, file, "/state");
  write_attribute<double>(state.get(), "next_snapshot_time", s.next_snapshot_time, file, "/state");

  const std::string sp = "/state/statistics";
  const RunStatistics& st = s.stats;
  H5Handle stats = create_group(state.get(), "statistics", file, sp);
  write_attribute<std::int64_t>(stats.get(), "steps", st.steps, file, sp);
  write_attribute<std::int64_t>(stats.get(), "ppe_iterations_total", st.ppe_iterations_total, file, sp);
  write_attribute<std::int64_t>(stats.get(), "ppe_iterations_max", st.ppe_iterations_max, file, sp);
  write_attribute<double>(stats.get(), "ppe_residual_max", st.ppe_residual_max, file, sp);
  write_attribute<double>(stats.get(), "dt_min", st.dt_min, file, sp);
  write_attribute<double>(stats.get(), "dt_max", st.dt_max, file, sp);
  write_attribute<double>(stats.get(), "volume_error_max", st.volume_error_max, file, sp);
  write_attribute<double>(stats.get(), "volume_error_last", st.volume_error_last, file, sp);
  write_attribute<double>(stats.get(), "volume_error_mean_max", st.volume_error_mean_max, file, sp);
  write_attribute<double>(stats.get(), "interior_volume_error_max", st.interior_volume_error_max, file, sp);

  const std::string tp = "/state/statistics/times";
  const PhaseTimes& t = st.times;
  H5Handle times = create_group(stats.get(), "times", file, tp);
  write_attribute<double>(times.get(), "neighbours", t.neighbours, file, tp);
  write_attribute<double>(times.get(), "ppe_assembly", t.ppe_assembly, file, tp);
  write_attribute<double>(times.get(), "ppe_solve", t.ppe_solve, file, tp);
  write_attribute<double>(times.get(), "other", t.other, file, tp);
  write_attribute<double>(times.get(), "output", t.output, file, tp);
  write_attribute<double>(times.get(), "bodies", t.bodies, file, tp);
}

RunState read_state(hid_t root, const std::string& file) {
  RunState s;
  H5Handle state = open_group(root, "state", file, "/state");
  s.time = read_attribute<double>(state.get(), "time", file, "/state");
  s.step = read_attribute<std::int64_t>(state.get(), "step", file, "/state");
  s.dt = read_attribute<double>(state.get(), "dt", file, "/state");
  s.snapshot_count = read_attribute<std::int64_t>(state.get(), "snapshot_count", file, "/state");
  s.next_snapshot_time = read_attribute<double>(state.get(), "next_snapshot_time", file, "/state");

  const std::string sp = "/state/statistics";
  RunStatistics& st = s.stats;
  H5Handle stats = open_group(state.get(), "statistics", file, sp);
  st.steps = read_attribute<std::int64_t>(stats.get(), "steps", file, sp);
  st.ppe_iterations_total = read_attribute<std::int64_t>(stats.get(), "ppe_iterations_total", file, sp);
  st.ppe_iterations_max = read_attribute<std::int64_t>(stats.get(), "ppe_iterations_max", file, sp);
  st.ppe_residual_max = read_attribute<double>(stats.get(), "ppe_residual_max", file, sp);
  st.dt_min = read_attribute<double>(stats.get(), "dt_min", file, sp);
  st.dt_max = read_attribute<double>(stats.get(), "dt_max", file, sp);
  st.volume_error_max = read_attribute<double>(stats.get(), "volume_error_max", file, sp);
  st.volume_error_last = read_attribute<double>(stats.get(), "volume_error_last", file, sp);
  st.volume_error_mean_max = read_attribute<double>(stats.get(), "volume_error_mean_max", file, sp);
  // Absent from checkpoints written before 2026-12-17 (fourth session): those resume with the figure from then on.
  if (H5Aexists(stats.get(), "interior_volume_error_max") > 0)
    st.interior_volume_error_max = read_attribute<double>(stats.get(), "interior_volume_error_max", file, sp);

  const std::string tp = "/state/statistics/times";
  PhaseTimes& t = st.times;
  H5Handle times = open_group(stats.get(), "times", file, tp);
  t.neighbours = read_attribute<double>(times.get(), "neighbours", file, tp);
  t.ppe_assembly = read_attribute<double>(times.get(), "ppe_assembly", file, tp);
  t.ppe_solve = read_attribute<double>(times.get(), "ppe_solve", file, tp);
  t.other = read_attribute<double>(times.get(), "other", file, tp);
  t.output = read_attribute<double>(times.get(), "output", file, tp);
  // Absent in checkpoints written before the bodies phase was timed on its own.
  t.bodies = has_attribute(times.get(), "bodies") ? read_attribute<double>(times.get(), "bodies", file, tp) : 0.0;
  return s;
}

void write_fields(hid_t root, const char* name, const fields::MaxFieldsState& m, const std::string& file) {
  const std::string where = std::string("/") + name;
  H5Handle g = create_group(root, name, file, where);
  write_attribute<std::int32_t>(g.get(), "dimension", m.dimension, file, where);
  write_attribute<double>(g.get(), "dx", m.dx, file, where);
  write_attribute<double>(g.get(), "threshold", m.threshold, file, where);
  write_attribute<double>(g.get(), "last_update_time", m.last_update_time, file, where);
  write_attribute<std::int64_t>(g.get(), "updates", m.updates, file, where);
  write_attribute<double>(g.get(), "x0", m.grid.x0, file, where);
  write_attribute<double>(g.get(), "y0", m.grid.y0, file, where);
  write_attribute<double>(g.get(), "cell", m.grid.cell, file, where);
  write_attribute<std::int32_t>(g.get(), "nx", m.grid.nx, file, where);
  write_attribute<std::int32_t>(g.get(), "ny", m.grid.ny, file, where);
  const auto rows = static_cast<std::size_t>(m.grid.ny), cols = static_cast<std::size_t>(m.grid.nx);
  const std::size_t n = rows * cols;
  const auto put = [&](const char* field, const std::vector<double>& v) {
    if (v.size() != n) refuse(file, where + "/" + field + " has " + std::to_string(v.size()) + " values, expected " +
                                        std::to_string(n));
    write_dataset<double>(g.get(), field, v.data(), rows, cols, file, where);
  };
  put("ground", m.ground);
  put("depth_max", m.depth_max);
  put("speed_max", m.speed_max);
  put("momentum_flux_max", m.momentum_flux_max);
  put("arrival_time", m.arrival_time);
  put("duration", m.duration);
  if (m.building.size() != n) refuse(file, where + "/building has the wrong size");
  write_dataset<std::uint8_t>(g.get(), "building", m.building.data(), rows, cols, file, where);
}

void write_bodies(hid_t root, const BodiesCheckpoint& b, const std::string& file) {
  const std::string where = "/bodies";
  if (b.state.size() % 13 != 0 || b.contact_memory.size() % 12 != 0 || b.coupling.size() != 6 * (b.state.size() / 13))
    refuse(file, where + ": malformed body state");
  H5Handle g = create_group(root, "bodies", file, where);
  const std::size_t n = b.state.size() / 13, k = b.contact_memory.size() / 12;
  write_attribute<std::int64_t>(g.get(), "count", static_cast<std::int64_t>(n), file, where);
  write_attribute<std::int64_t>(g.get(), "contacts", static_cast<std::int64_t>(k), file, where);
  if (n > 0) write_dataset<double>(g.get(), "state", b.state.data(), n, 13, file, where);
  if (n > 0) write_dataset<double>(g.get(), "coupling", b.coupling.data(), n, 6, file, where);
  if (k > 0) write_dataset<double>(g.get(), "contact_memory", b.contact_memory.data(), k, 12, file, where);
}

std::optional<BodiesCheckpoint> read_bodies(hid_t root, const std::string& file) {
  if (!has_link(root, "bodies")) return std::nullopt;
  const std::string where = "/bodies";
  H5Handle g = open_group(root, "bodies", file, where);
  const auto n = read_attribute<std::int64_t>(g.get(), "count", file, where);
  const auto k = read_attribute<std::int64_t>(g.get(), "contacts", file, where);
  if (n < 0 || k < 0) refuse(file, where + ": negative count or contacts");
  BodiesCheckpoint b;
  if (n > 0) b.state = read_dataset<double>(g.get(), "state", static_cast<std::size_t>(n), 13, file, where);
  if (n > 0) b.coupling = read_dataset<double>(g.get(), "coupling", static_cast<std::size_t>(n), 6, file, where);
  if (k > 0) b.contact_memory = read_dataset<double>(g.get(), "contact_memory", static_cast<std::size_t>(k), 12, file, where);
  return b;
}

void write_open_boundaries(hid_t root, const std::vector<double>& state, const std::string& file) {
  const std::string where = "/open_boundaries";
  H5Handle g = create_group(root, "open_boundaries", file, where);
  write_attribute<std::int64_t>(g.get(), "count", static_cast<std::int64_t>(state.size()), file, where);
  if (!state.empty()) write_dataset<double>(g.get(), "state", state.data(), state.size(), 0, file, where);
}

std::optional<std::vector<double>> read_open_boundaries(hid_t root, const std::string& file) {
  if (!has_link(root, "open_boundaries")) return std::nullopt;
  const std::string where = "/open_boundaries";
  H5Handle g = open_group(root, "open_boundaries", file, where);
  const auto n = read_attribute<std::int64_t>(g.get(), "count", file, where);
  if (n < 0) refuse(file, where + ": negative count");
  if (n == 0) return std::vector<double>{};
  return read_dataset<double>(g.get(), "state", static_cast<std::size_t>(n), 0, file, where);
}

std::optional<fields::MaxFieldsState> read_fields(hid_t root, const char* name, const std::string& file) {
  if (!has_link(root, name)) return std::nullopt;
  const std::string where = std::string("/") + name;
  H5Handle g = open_group(root, name, file, where);
  fields::MaxFieldsState m;
  m.dimension = read_attribute<std::int32_t>(g.get(), "dimension", file, where);
  m.dx = read_attribute<double>(g.get(), "dx", file, where);
  m.threshold = read_attribute<double>(g.get(), "threshold", file, where);
  m.last_update_time = read_attribute<double>(g.get(), "last_update_time", file, where);
  m.updates = read_attribute<std::int64_t>(g.get(), "updates", file, where);
  m.grid.x0 = read_attribute<double>(g.get(), "x0", file, where);
  m.grid.y0 = read_attribute<double>(g.get(), "y0", file, where);
  m.grid.cell = read_attribute<double>(g.get(), "cell", file, where);
  m.grid.nx = read_attribute<std::int32_t>(g.get(), "nx", file, where);
  m.grid.ny = read_attribute<std::int32_t>(g.get(), "ny", file, where);
  if (m.grid.nx <= 0 || m.grid.ny <= 0) refuse(file, where + ": the grid is empty");
  const auto rows = static_cast<std::size_t>(m.grid.ny), cols = static_cast<std::size_t>(m.grid.nx);
  m.ground = read_dataset<double>(g.get(), "ground", rows, cols, file, where);
  m.depth_max = read_dataset<double>(g.get(), "depth_max", rows, cols, file, where);
  m.speed_max = read_dataset<double>(g.get(), "speed_max", rows, cols, file, where);
  m.momentum_flux_max = read_dataset<double>(g.get(), "momentum_flux_max", rows, cols, file, where);
  m.arrival_time = read_dataset<double>(g.get(), "arrival_time", rows, cols, file, where);
  m.duration = read_dataset<double>(g.get(), "duration", rows, cols, file, where);
  m.building = read_dataset<std::uint8_t>(g.get(), "building", rows, cols, file, where);
  return m;
}

H5Handle open_checkpoint(const std::filesystem::path& path, const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) refuse(file, "checkpoint not found");
  if (H5Fis_hdf5(file.c_str()) <= 0) refuse(file, "is not an HDF5 file, so not a checkpoint");
  H5Handle f = check_file(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), file, "opening");
  if (!has_attribute(f.get(), "format")) refuse(file, "has no format attribute; not an inundate checkpoint");
  const std::string format = read_string_attribute(f.get(), "format", file, "/");
  if (format != kCheckpointFormat)
    refuse(file, "has format \"" + format + "\", expected \"" + kCheckpointFormat +
                     "\"; refusing to resume from it");
  return f;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Particles& p, const RunState& s,
                      const std::string& scenario_hash, const fields::MaxFieldsState* fields,
                      const fields::MaxFieldsState* fields_end, const BodiesCheckpoint* bodies,
                      const std::vector<double>* open_boundaries) {
  const std::string file = path.string();
  const std::filesystem::path tmp = temp_path_for(path);
  const std::string tmp_file = tmp.string();
  QuietErrors quiet;
  try {
    H5Handle f = check_file(H5Fcreate(tmp_file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), tmp_file,
                            "creating");
    write_string_attribute(f.get(), "format", kCheckpointFormat, tmp_file, "/");
    write_attribute<std::int32_t>(f.get(), "dimension", p.dimension, tmp_file, "/");
    write_attribute<std::int64_t>(f.get(), "particle_count", static_cast<std::int64_t>(p.size()), tmp_file, "/");
    write_string_attribute(f.get(), "scenario_hash", scenario_hash, tmp_file, "/");
    {
      H5Handle particles = create_group(f.get(), "particles", tmp_file, "/particles");
      write_particle_fields(particles.get(), "/particles", p, kAllFields, tmp_file);
    }
    write_state(f.get(), s, tmp_file);
    if (fields != nullptr) write_fields(f.get(), "fields", *fields, tmp_file);
    if (fields_end != nullptr) write_fields(f.get(), "fields_end", *fields_end, tmp_file);
    if (bodies != nullptr) write_bodies(f.get(), *bodies, tmp_file);
    if (open_boundaries != nullptr) write_open_boundaries(f.get(), *open_boundaries, tmp_file);
    check(f.close(), tmp_file, "closing");
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  commit_file(tmp, path, true);
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  const std::string file = path.string();
  QuietErrors quiet;
  H5Handle f = open_checkpoint(path, file);

  Checkpoint c;
  c.scenario_hash = read_string_attribute(f.get(), "scenario_hash", file, "/");
  const std::int32_t dimension = read_attribute<std::int32_t>(f.get(), "dimension", file, "/");
  if (dimension != 2 && dimension != 3)
    refuse(file, "dimension " + std::to_string(dimension) + " is neither 2 nor 3");
  const std::int64_t count = read_attribute<std::int64_t>(f.get(), "particle_count", file, "/");
  if (count < 0) refuse(file, "particle_count " + std::to_string(count) + " is negative");
  {
    H5Handle particles = open_group(f.get(), "particles", file, "/particles");
    read_particle_fields(particles.get(), "/particles", static_cast<std::size_t>(count), c.particles, file);
  }
  c.particles.dimension = dimension;
  c.state = read_state(f.get(), file);
  c.fields = read_fields(f.get(), "fields", file);
  c.fields_end = read_fields(f.get(), "fields_end", file);
  c.bodies = read_bodies(f.get(), file);
  c.open_boundaries = read_open_boundaries(f.get(), file);
  check(f.close(), file, "closing");
  return c;
}

CheckpointFields read_checkpoint_fields(const std::filesystem::path& path) {
  const std::string file = path.string();
  QuietErrors quiet;
  H5Handle f = open_checkpoint(path, file);
  CheckpointFields c;
  {
    H5Handle state = open_group(f.get(), "state", file, "/state");
    c.time = read_attribute<double>(state.get(), "time", file, "/state");
    c.step = read_attribute<std::int64_t>(state.get(), "step", file, "/state");
  }
  c.fields = read_fields(f.get(), "fields", file);
  c.fields_end = read_fields(f.get(), "fields_end", file);
  check(f.close(), file, "closing");
  return c;
}

}  // namespace inundate::sim::io
