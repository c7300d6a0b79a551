#include "inundate/simulation/io/particle_dump.hpp"

#include <system_error>

#include "atomic_file.hpp"
#include "h5_util.hpp"
#include "particle_fields.hpp"
#include "xdmf.hpp"

namespace inundate::sim::io {

using namespace detail;

namespace {

Particles select(const Particles& p, const std::vector<std::size_t>& indices, const std::string& file) {
  Particles out;
  out.dimension = p.dimension;
  out.reserve(indices.size());
  for (const std::size_t i : indices) {
    if (i >= p.size())
      refuse(file, "particle index " + std::to_string(i) + " is out of range (" + std::to_string(p.size()) +
                       " particles)");
    out.position.push_back(p.position[i]);
    out.velocity.push_back(p.velocity[i]);
    out.pressure.push_back(p.pressure[i]);
    out.kind.push_back(p.kind[i]);
    out.id.push_back(p.id[i]);
    out.normal.push_back(p.normal[i]);
    out.wall_ref.push_back(p.wall_ref[i]);
    out.body.push_back(p.body[i]);
  }
  return out;
}

std::string dump_xdmf(const std::string& h5_name, std::size_t count, double time) {
  XdmfGrid g;
  g.name = "dump";
  g.has_time = true;
  g.time = time;
  g.count = count;
  g.position = "/position";
  g.attributes = {
      {"velocity", "/velocity", true, "Float", 8}, {"pressure", "/pressure", false, "Float", 8},
      {"kind", "/kind", false, "UChar", 1},        {"id", "/id", false, "Int", 8},
      {"index", "/index", false, "Int", 8},        {"normal", "/normal", true, "Float", 8},
      {"wall_ref", "/wall_ref", false, "Int", 4},  {"body", "/body", false, "Int", 4},
  };
  return xdmf_document(h5_name, {g}, false);
}

}  // namespace

void write_particle_dump(const std::filesystem::path& path, const Particles& p, const std::vector<std::size_t>& indices,
                         double time, const std::string& reason) {
  const std::string file = path.string();
  const Particles chosen = select(p, indices, file);
  std::vector<std::int64_t> index(indices.begin(), indices.end());

  const std::filesystem::path tmp = temp_path_for(path);
  const std::string tmp_file = tmp.string();
  QuietErrors quiet;
  try {
    H5Handle f = check_file(H5Fcreate(tmp_file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), tmp_file,
                            "creating");
    write_string_attribute(f.get(), "format", kDumpFormat, tmp_file, "/");
    write_string_attribute(f.get(), "reason", reason, tmp_file, "/");
    write_attribute<double>(f.get(), "time", time, tmp_file, "/");
    write_attribute<std::int32_t>(f.get(), "dimension", p.dimension, tmp_file, "/");
    write_attribute<std::int64_t>(f.get(), "particle_count", static_cast<std::int64_t>(p.size()), tmp_file, "/");
    write_dataset<std::int64_t>(f.get(), "index", index.data(), index.size(), 0, tmp_file, "/");
    write_particle_fields(f.get(), "/", chosen, kAllFields, tmp_file);
    check(f.close(), tmp_file, "closing");
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  commit_file(tmp, path, false);
  write_text_atomically(std::filesystem::path(path).replace_extension(".xdmf"),
                        dump_xdmf(path.filename().string(), chosen.size(), time));
}

}  // namespace inundate::sim::io
