#include "mesh_files.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace inundate::tools {
namespace {

namespace fs = std::filesystem;

template <class T>
void put(std::ofstream& out, T value) {  // little-endian on every platform this builds on (x86_64, aarch64)
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}

void write_ply(const fs::path& path, const geometry::SurfaceMesh& m) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  out << "ply\nformat binary_little_endian 1.0\ncomment inundate: local frame (see the .georef.json beside it)\n"
      << "element vertex " << m.vertices.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << m.triangles.size() + m.quads.size() << "\nproperty list uchar uint vertex_indices\n"
      << "end_header\n";
  for (const auto& v : m.vertices)
    for (float c : v) put(out, c);
  for (const auto& t : m.triangles) {
    put(out, static_cast<std::uint8_t>(3));
    for (std::uint32_t i : t) put(out, i);
  }
  for (const auto& q : m.quads) {
    put(out, static_cast<std::uint8_t>(4));
    for (std::uint32_t i : q) put(out, i);
  }
  if (!out) throw std::runtime_error(path.string() + ": write failed (disk full?)");
}

void write_obj(const fs::path& path, const geometry::SurfaceMesh& m) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(path.string() + ": cannot write");
  std::fprintf(f, "# inundate: local frame (see the .georef.json beside it)\n");
  for (const auto& v : m.vertices) std::fprintf(f, "v %.9g %.9g %.9g\n", v[0], v[1], v[2]);
  for (const auto& t : m.triangles) std::fprintf(f, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
  for (const auto& q : m.quads) std::fprintf(f, "f %u %u %u %u\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) throw std::runtime_error(path.string() + ": write failed (disk full?)");
}

}  // namespace

void write_mesh_files(const fs::path& stem, const geometry::SurfaceMesh& mesh, const std::string& crs_wkt,
                      const std::array<double, 2>& origin) {
  fs::create_directories(stem.parent_path());
  write_ply(fs::path(stem.string() + ".ply"), mesh);
  write_obj(fs::path(stem.string() + ".obj"), mesh);
  const nlohmann::json georef{
      {"crs_wkt", crs_wkt},
      {"origin", {origin[0], origin[1]}},
      {"frame", "local: x = easting - origin[0], y = northing - origin[1], z = height in the CRS (m)"}};
  std::ofstream(stem.string() + ".georef.json") << georef.dump(2) << "\n";
}

}  // namespace inundate::tools
