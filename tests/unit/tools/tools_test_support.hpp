#pragma once
// Shared by the tools/ unit tests: the tiny dam break, temporary directories, HDF5 and file helpers.
#include <hdf5.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/tools/run_scenario.hpp"

namespace inundate::tools::testing {

// A 0.2 x 0.4 m water column in a 0.8 x 0.6 m tank, dx 0.02 m, 0.05 s: 516 particles, 30 steps.
inline const char* kTinyDamBreak = R"(name: tiny
dimension: 2
dx: 0.02
duration: 0.05
outputs:
  snapshot_interval: 0.01
  checkpoint_interval: 4
  gauges:
    - {name: toe, type: front, position: [0, 0], axis: x, direction: +1}
    - {name: height, type: water_level, position: [0.05, 0]}
    - {name: wall_pressure, type: pressure, position: [0.01, 0.03]}
scene:
  - type: box
    name: tank
    min: [0, 0]
    max: [0.8, 0.6]
    hollow: true
    open_faces: [ymax]
    children:
      - {type: water, name: column, min: [0, 0], max: [0.2, 0.4]}
)";

inline scenarios::Scenario tiny_scenario(const std::vector<std::string>& sets = {}) {
  std::vector<scenarios::Override> overrides;
  for (const auto& s : sets) overrides.push_back(scenarios::parse_override(s));
  return scenarios::parse_scenario(kTinyDamBreak, "tiny.yaml", overrides);
}

// A fresh directory under the system temp directory, removed with its contents at the end.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("inundate_tools_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// Quiet, single-threaded (bitwise comparable) options; messages are kept in `log`.
inline RunOptions quiet_options(const std::filesystem::path& out, std::vector<std::string>* log = nullptr) {
  RunOptions o;
  o.out_dir = out;
  o.threads = 1;
  o.progress_bar = false;
  o.log = [log](std::string line) {
    if (log) log->push_back(std::move(line));
  };
  return o;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The raw bytes of a dataset (any type), read with its own file type as the memory type.
inline std::vector<unsigned char> read_dataset_bytes(const std::filesystem::path& file, const std::string& name) {
  std::vector<unsigned char> bytes;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return bytes;
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  if (d >= 0) {
    const hid_t type = H5Dget_type(d);
    const hid_t space = H5Dget_space(d);
    const auto points = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
    bytes.resize(points * H5Tget_size(type));
    if (H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0) bytes.clear();
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(d);
  }
  H5Fclose(f);
  return bytes;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace inundate::tools::testing
