#include "inundate/simulation/io/case_file.hpp"

#include <system_error>

#include "atomic_file.hpp"
#include "h5_util.hpp"
#include "particle_fields.hpp"

namespace inundate::sim::io {

using namespace detail;

void write_case(const std::filesystem::path& path, const CaseData& data) {
  const std::filesystem::path tmp = temp_path_for(path);
  const std::string file = tmp.string();
  QuietErrors quiet;
  try {
    H5Handle f = check_file(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), file, "creating");
    write_string_attribute(f.get(), "format", kCaseFormat, file, "/");
    write_attribute<std::int32_t>(f.get(), "dimension", data.particles.dimension, file, "/");
    write_attribute<double>(f.get(), "dx", data.dx, file, "/");
    write_string_attribute(f.get(), "hash", data.hash, file, "/");
    write_string_attribute(f.get(), "crs_wkt", data.crs_wkt, file, "/");
    write_double_array_attribute(f.get(), "origin", {data.origin[0], data.origin[1]}, file, "/");
    write_string_attribute(f.get(), "buildings_json", data.buildings_json, file, "/");
    write_string_attribute(f.get(), "gauges_json", data.gauges_json, file, "/");
    write_string_attribute(f.get(), "inputs_json", data.inputs_json, file, "/");
    write_attribute<std::int64_t>(f.get(), "particle_count", static_cast<std::int64_t>(data.particles.size()), file,
                                  "/");
    write_particle_fields(f.get(), "/", data.particles, kAllFields, file);
    if (data.terrain.nx > 0) {
      H5Handle g = check_group(H5Gcreate2(f.get(), "terrain", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file,
                               "creating /terrain");
      const CaseTerrain& t = data.terrain;
      write_dataset<float>(g.get(), "height", t.height.data(), static_cast<std::size_t>(t.ny),
                           static_cast<std::size_t>(t.nx), file, "/terrain");
      write_attribute<double>(g.get(), "x0", t.x0, file, "/terrain");
      write_attribute<double>(g.get(), "y0", t.y0, file, "/terrain");
      write_attribute<double>(g.get(), "cell", t.cell, file, "/terrain");
    }
    check(f.close(), file, "closing");
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  commit_file(tmp, path, true);
}

CaseData read_case(const std::filesystem::path& path) {
  const std::string file = path.string();
  QuietErrors quiet;
  H5Handle f = check_file(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), file, "opening");
  const std::string format = read_string_attribute(f.get(), "format", file, "/");
  if (format != kCaseFormat) refuse(file, "format is '" + format + "', expected '" + std::string(kCaseFormat) + "'");
  CaseData data;
  data.particles.dimension = read_attribute<std::int32_t>(f.get(), "dimension", file, "/");
  data.dx = read_attribute<double>(f.get(), "dx", file, "/");
  data.hash = read_string_attribute(f.get(), "hash", file, "/");
  data.crs_wkt = read_string_attribute(f.get(), "crs_wkt", file, "/");
  const std::vector<double> origin = read_double_array_attribute(f.get(), "origin", 2, file, "/");
  data.origin = {origin[0], origin[1]};
  data.buildings_json = read_string_attribute(f.get(), "buildings_json", file, "/");
  data.gauges_json = read_string_attribute(f.get(), "gauges_json", file, "/");
  data.inputs_json = read_string_attribute(f.get(), "inputs_json", file, "/");
  const auto n = static_cast<std::size_t>(read_attribute<std::int64_t>(f.get(), "particle_count", file, "/"));
  read_particle_fields(f.get(), "/", n, data.particles, file);
  if (has_link(f.get(), "terrain")) {
    H5Handle g = check_group(H5Gopen2(f.get(), "terrain", H5P_DEFAULT), file, "opening /terrain");
    CaseTerrain& t = data.terrain;
    t.x0 = read_attribute<double>(g.get(), "x0", file, "/terrain");
    t.y0 = read_attribute<double>(g.get(), "y0", file, "/terrain");
    t.cell = read_attribute<double>(g.get(), "cell", file, "/terrain");
    H5Handle set = check_dataset(H5Dopen2(g.get(), "height", H5P_DEFAULT), file, "opening /terrain/height");
    H5Handle space = check_space(H5Dget_space(set.get()), file, "reading /terrain/height");
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(space.get()) != 2) refuse(file, "/terrain/height is not two-dimensional");
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    t.ny = static_cast<int>(dims[0]);
    t.nx = static_cast<int>(dims[1]);
    t.height = read_dataset<float>(g.get(), "height", dims[0], dims[1], file, "/terrain");
  }
  return data;
}

std::string read_case_hash(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "";
  try {
    const std::string file = path.string();
    QuietErrors quiet;
    H5Handle f = check_file(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), file, "opening");
    if (read_string_attribute(f.get(), "format", file, "/") != kCaseFormat) return "";
    return read_string_attribute(f.get(), "hash", file, "/");
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace inundate::sim::io
