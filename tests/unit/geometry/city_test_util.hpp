#pragma once
// Helpers of the city-data tests: a scratch folder, file writing, closedness of a triangle mesh.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>

#include "../../../geometry/src/gis/city_data.hpp"

namespace city_test {

inline std::filesystem::path scratch(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("inundate_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

inline std::string data(const std::string& rel) { return std::string(INUNDATE_TEST_DATA) + "/" + rel; }

// Every directed edge has exactly one opposite and no edge repeats: closed and consistently oriented.
inline bool closed(const inundate::geometry::TriangleMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> e;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++e[{t[k], t[(k + 1) % 3]}];
  for (const auto& [k, n] : e) {
    if (n != 1) return false;
    auto it = e.find({k.second, k.first});
    if (it == e.end() || it->second != 1) return false;
  }
  return !m.triangles.empty();
}

}  // namespace city_test
