// Checkpoint round trip: every array and state field comes back bit for bit, atomically written.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "inundate/simulation/io/checkpoint.hpp"
#include "inundate/simulation/io/snapshot_file.hpp"

#include "io_test_support.hpp"

namespace fs = std::filesystem;
using namespace inundate::sim;

namespace {

using inundate::sim::testing::TempDir;

// Values that a text or lossy round trip would change: 0.1+0.2, denormals, -0.0, extremes.
double odd(std::size_t i, int salt) {
  const double table[] = {0.1 + 0.2,
                          std::numeric_limits<double>::denorm_min(),
                          -0.0,
                          std::numeric_limits<double>::min() / 3.0,  // denormal
                          std::numeric_limits<double>::max(),
                          -std::numeric_limits<double>::epsilon(),
                          1.0 / 3.0,
                          -12345.678901234567};
  return table[(i * 3 + static_cast<std::size_t>(salt)) % 8] * (1.0 + 1e-15 * static_cast<double>(i));
}

Particles odd_particles(std::size_t n, int dimension) {
  Particles p;
  p.dimension = dimension;
  for (std::size_t i = 0; i < n; ++i) {
    const Kind k = static_cast<Kind>(i % kKindCount);
    p.add({odd(i, 0), odd(i, 1), dimension == 3 ? odd(i, 2) : 0.0}, k, {odd(i, 3), odd(i, 4), 0.0},
          k == Kind::Body ? static_cast<std::int32_t>(i / 4) : -1);
    p.velocity[i] = {odd(i, 5), odd(i, 6), odd(i, 7)};
    p.pressure[i] = odd(i, 2) * 1e5;
    p.id[i] = 1'000'000'000'000LL + static_cast<std::int64_t>(i * 7);
    p.wall_ref[i] = k == Kind::Dummy ? static_cast<std::int32_t>(i - 1) : -1;
  }
  return p;
}

RunState odd_state() {
  RunState s;
  s.time = 0.1 + 0.2;
  s.step = 123456789012LL;
  s.dt = std::numeric_limits<double>::denorm_min() * 7;
  s.snapshot_count = 42;
  s.next_snapshot_time = 1.0 / 3.0;
  s.stats.steps = 9'000'000'000LL;
  s.stats.ppe_iterations_total = 77;
  s.stats.ppe_iterations_max = 13;
  s.stats.ppe_residual_max = 1e-300;
  s.stats.dt_min = std::numeric_limits<double>::infinity();
  s.stats.dt_max = 0.7 * 0.1;
  s.stats.volume_error_max = -0.0;
  s.stats.volume_error_last = std::numeric_limits<double>::min() / 2;
  s.stats.volume_error_mean_max = 0.1 + 0.2;
  s.stats.times = {0.1, 0.2, 0.3 + 1e-17, 4.4, 5.5e-9};
  return s;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_bitwise_equal(const Particles& a, const Particles& b) {
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_TRUE(same_bits(a.position, b.position));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.pressure, b.pressure));
  EXPECT_TRUE(same_bits(a.kind, b.kind));
  EXPECT_TRUE(same_bits(a.id, b.id));
  EXPECT_TRUE(same_bits(a.normal, b.normal));
  EXPECT_TRUE(same_bits(a.wall_ref, b.wall_ref));
  EXPECT_TRUE(same_bits(a.body, b.body));
}

void expect_bitwise_equal(const RunState& a, const RunState& b) {
  EXPECT_TRUE(same_bits(a.time, b.time));
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(same_bits(a.dt, b.dt));
  EXPECT_EQ(a.snapshot_count, b.snapshot_count);
  EXPECT_TRUE(same_bits(a.next_snapshot_time, b.next_snapshot_time));
  EXPECT_EQ(a.stats.steps, b.stats.steps);
  EXPECT_EQ(a.stats.ppe_iterations_total, b.stats.ppe_iterations_total);
  EXPECT_EQ(a.stats.ppe_iterations_max, b.stats.ppe_iterations_max);
  EXPECT_TRUE(same_bits(a.stats.ppe_residual_max, b.stats.ppe_residual_max));
  EXPECT_TRUE(same_bits(a.stats.dt_min, b.stats.dt_min));
  EXPECT_TRUE(same_bits(a.stats.dt_max, b.stats.dt_max));
  EXPECT_TRUE(same_bits(a.stats.volume_error_max, b.stats.volume_error_max));
  EXPECT_TRUE(same_bits(a.stats.volume_error_last, b.stats.volume_error_last));
  EXPECT_TRUE(same_bits(a.stats.volume_error_mean_max, b.stats.volume_error_mean_max));
  EXPECT_TRUE(same_bits(a.stats.times.neighbours, b.stats.times.neighbours));
  EXPECT_TRUE(same_bits(a.stats.times.ppe_assembly, b.stats.times.ppe_assembly));
  EXPECT_TRUE(same_bits(a.stats.times.ppe_solve, b.stats.times.ppe_solve));
  EXPECT_TRUE(same_bits(a.stats.times.other, b.stats.times.other));
  EXPECT_TRUE(same_bits(a.stats.times.output, b.stats.times.output));
}

std::size_t file_count(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// Runs `f` expecting a std::runtime_error whose message contains every one of `parts`.
template <class F>
void expect_error(F f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no exception thrown";
  } catch (const std::runtime_error& e) {
    for (const std::string& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(IoCheckpoint, RoundTripIsBitwiseIn2D) {
  TempDir dir;
  const fs::path path = dir.path / "checkpoint.h5";
  const Particles p = odd_particles(37, 2);
  const RunState s = odd_state();
  io::write_checkpoint(path, p, s, "sha256:0123abcd");

  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir.path / "checkpoint.h5.tmp"));
  EXPECT_EQ(file_count(dir.path), 1u);

  const io::Checkpoint c = io::read_checkpoint(path);
  expect_bitwise_equal(p, c.particles);
  expect_bitwise_equal(s, c.state);
  EXPECT_EQ(c.scenario_hash, "sha256:0123abcd");
}

TEST(IoCheckpoint, RoundTripIsBitwiseIn3DAndDefaultState) {
  TempDir dir;
  const fs::path path = dir.path / "checkpoint.h5";
  const Particles p = odd_particles(11, 3);
  const RunState s;  // dt_min = +infinity
  io::write_checkpoint(path, p, s, "");
  const io::Checkpoint c = io::read_checkpoint(path);
  expect_bitwise_equal(p, c.particles);
  expect_bitwise_equal(s, c.state);
  EXPECT_EQ(c.scenario_hash, "");
}

TEST(IoCheckpoint, EmptyParticleSetRoundTrips) {
  TempDir dir;
  const fs::path path = dir.path / "checkpoint.h5";
  Particles p;
  p.dimension = 3;
  io::write_checkpoint(path, p, odd_state(), "h");
  const io::Checkpoint c = io::read_checkpoint(path);
  EXPECT_EQ(c.particles.size(), 0u);
  EXPECT_EQ(c.particles.dimension, 3);
  expect_bitwise_equal(odd_state(), c.state);
}

TEST(IoCheckpoint, OverwritesThePreviousCheckpoint) {
  TempDir dir;
  const fs::path path = dir.path / "checkpoint.h5";
  io::write_checkpoint(path, odd_particles(5, 2), RunState{}, "first");
  const Particles p = odd_particles(8, 2);
  io::write_checkpoint(path, p, odd_state(), "second");
  EXPECT_EQ(file_count(dir.path), 1u);
  const io::Checkpoint c = io::read_checkpoint(path);
  expect_bitwise_equal(p, c.particles);
  EXPECT_EQ(c.scenario_hash, "second");
}

TEST(IoCheckpoint, HasTheDocumentedLayout) {
  TempDir dir;
  const fs::path path = dir.path / "checkpoint.h5";
  io::write_checkpoint(path, odd_particles(6, 2), odd_state(), "abc");

  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  struct Expect {
    const char* path;
    H5T_class_t cls;
    std::size_t size;
    int rank;
  };
  for (const Expect& e : {Expect{"/particles/position", H5T_FLOAT, 8, 2}, Expect{"/particles/velocity", H5T_FLOAT, 8, 2},
                          Expect{"/particles/pressure", H5T_FLOAT, 8, 1}, Expect{"/particles/kind", H5T_INTEGER, 1, 1},
                          Expect{"/particles/id", H5T_INTEGER, 8, 1}, Expect{"/particles/normal", H5T_FLOAT, 8, 2},
                          Expect{"/particles/wall_ref", H5T_INTEGER, 4, 1}, Expect{"/particles/body", H5T_INTEGER, 4, 1}}) {
    const hid_t d = H5Dopen2(f, e.path, H5P_DEFAULT);
    ASSERT_GE(d, 0) << e.path;
    const hid_t t = H5Dget_type(d);
    const hid_t sp = H5Dget_space(d);
    hsize_t dims[2] = {};
    EXPECT_EQ(H5Tget_class(t), e.cls) << e.path;
    EXPECT_EQ(H5Tget_size(t), e.size) << e.path;
    EXPECT_EQ(H5Sget_simple_extent_dims(sp, dims, nullptr), e.rank) << e.path;
    EXPECT_EQ(dims[0], 6u) << e.path;
    if (e.rank == 2) {
      EXPECT_EQ(dims[1], 3u) << e.path;
    }
    H5Sclose(sp);
    H5Tclose(t);
    H5Dclose(d);
  }
  for (const char* a : {"format", "dimension", "particle_count", "scenario_hash"}) EXPECT_GT(H5Aexists(f, a), 0) << a;
  const hid_t state = H5Gopen2(f, "/state", H5P_DEFAULT);
  for (const char* a : {"time", "step", "dt", "snapshot_count", "next_snapshot_time"})
    EXPECT_GT(H5Aexists(state, a), 0) << a;
  H5Gclose(state);
  const hid_t stats = H5Gopen2(f, "/state/statistics", H5P_DEFAULT);
  for (const char* a : {"steps", "ppe_iterations_total", "ppe_iterations_max", "ppe_residual_max", "dt_min", "dt_max",
                        "volume_error_max", "volume_error_last", "volume_error_mean_max"})
    EXPECT_GT(H5Aexists(stats, a), 0) << a;
  H5Gclose(stats);
  const hid_t times = H5Gopen2(f, "/state/statistics/times", H5P_DEFAULT);
  for (const char* a : {"neighbours", "ppe_assembly", "ppe_solve", "other", "output"})
    EXPECT_GT(H5Aexists(times, a), 0) << a;
  H5Gclose(times);
  H5Fclose(f);
}

TEST(IoCheckpoint, RefusesAFileOfAnotherFormat) {
  TempDir dir;
  const fs::path run = dir.path / "run.h5";
  { io::SnapshotFile snapshots(run, 0); }
  expect_error([&] { io::read_checkpoint(run); }, {run.string(), "inundate-run-1", "inundate-checkpoint-1"});

  const fs::path text = dir.path / "notes.h5";
  std::ofstream(text) << "not hdf5\n";
  expect_error([&] { io::read_checkpoint(text); }, {text.string(), "not an HDF5 file"});

  expect_error([&] { io::read_checkpoint(dir.path / "missing.h5"); }, {"missing.h5", "not found"});
}

TEST(IoCheckpoint, NamesWhatIsMissing) {
  TempDir dir;
  const fs::path path = dir.path / "checkpoint.h5";
  // Writes a good checkpoint, then removes `link` (a dataset or group) or attribute `attr` of `object`.
  const auto damaged = [&](const char* object, const char* link, const char* attr) {
    io::write_checkpoint(path, odd_particles(4, 2), odd_state(), "abc");
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    if (link != nullptr) {
      EXPECT_GE(H5Ldelete(f, link, H5P_DEFAULT), 0);
    }
    if (attr != nullptr) {
      const hid_t o = H5Oopen(f, object, H5P_DEFAULT);
      EXPECT_GE(H5Adelete(o, attr), 0);
      H5Oclose(o);
    }
    H5Fclose(f);
  };
  damaged(nullptr, "/particles/normal", nullptr);
  expect_error([&] { io::read_checkpoint(path); }, {path.string(), "missing dataset /particles/normal"});
  damaged(nullptr, "/state", nullptr);
  expect_error([&] { io::read_checkpoint(path); }, {path.string(), "missing group /state"});
  damaged("/state/statistics", nullptr, "dt_min");
  expect_error([&] { io::read_checkpoint(path); }, {path.string(), "dt_min", "/state/statistics"});
  damaged("/", nullptr, "scenario_hash");
  expect_error([&] { io::read_checkpoint(path); }, {path.string(), "scenario_hash"});
  damaged("/", nullptr, "format");
  expect_error([&] { io::read_checkpoint(path); }, {path.string(), "no format attribute"});
}

TEST(IoCheckpoint, RefusesWrongShapesAndTypes) {
  TempDir dir;
  const fs::path path = dir.path / "checkpoint.h5";
  // Writes a good checkpoint of 4 particles, then replaces /particles/NAME by `values` of `type`.
  const auto replaced = [&](const char* name, hid_t type, std::vector<std::int32_t> values) {
    io::write_checkpoint(path, odd_particles(4, 2), odd_state(), "abc");
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t g = H5Gopen2(f, "/particles", H5P_DEFAULT);
    EXPECT_GE(H5Ldelete(g, name, H5P_DEFAULT), 0);
    const hsize_t n = values.size();
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(g, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(H5Dwrite(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
    H5Dclose(d);
    H5Sclose(space);
    H5Gclose(g);
    H5Fclose(f);
  };
  replaced("pressure", H5T_STD_I32LE, {1, 2, 3, 4});
  expect_error([&] { io::read_checkpoint(path); }, {path.string(), "/particles/pressure is not float64"});
  replaced("wall_ref", H5T_STD_I32LE, {-1, 0, 1});
  expect_error([&] { io::read_checkpoint(path); }, {path.string(), "/particles/wall_ref has shape 3, expected 4"});
  replaced("wall_ref", H5T_STD_I32LE, {-1, 0, 9, -1});
  expect_error([&] { io::read_checkpoint(path); }, {path.string(), "wall_ref[2] = 9"});
}

TEST(IoCheckpoint, WriteFailureNamesTheFileAndLeavesNoTemporary) {
  TempDir dir;
  const fs::path path = dir.path / "no_such_dir" / "checkpoint.h5";
  expect_error([&] { io::write_checkpoint(path, odd_particles(3, 2), RunState{}, "x"); },
               {"checkpoint.h5.tmp", "creating"});
  EXPECT_EQ(file_count(dir.path), 0u);
}
