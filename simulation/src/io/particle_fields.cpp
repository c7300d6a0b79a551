#include "particle_fields.hpp"

#include <vector>

#include "h5_util.hpp"

namespace inundate::sim::io::detail {

namespace {

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out[3 * i + 0] = v[i].x;
    out[3 * i + 1] = v[i].y;
    out[3 * i + 2] = v[i].z;
  }
  return out;
}

void unflatten(const std::vector<double>& flat, std::vector<Vec3>& v) {
  v.resize(flat.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = {flat[3 * i + 0], flat[3 * i + 1], flat[3 * i + 2]};
}

void write_vec3(hid_t loc, const char* name, const std::vector<Vec3>& v, const std::string& file,
                std::string_view where) {
  const std::vector<double> flat = flatten(v);
  write_dataset<double>(loc, name, flat.data(), v.size(), 3, file, where);
}

}  // namespace

void write_particle_fields(hid_t loc, std::string_view where, const Particles& p, unsigned fields,
                           const std::string& file) {
  const std::size_t n = p.size();
  const auto same = [n](std::size_t m) { return m == n; };
  if (!same(p.velocity.size()) || !same(p.pressure.size()) || !same(p.kind.size()) || !same(p.id.size()) ||
      ((fields & kNormal) && !same(p.normal.size())) || ((fields & kWallRef) && !same(p.wall_ref.size())) ||
      ((fields & kBody) && !same(p.body.size())))
    refuse(file, "cannot write " + std::string(where) + ": particle arrays have different lengths (position has " +
                     std::to_string(n) + ")");
  if (fields & kPosition) write_vec3(loc, "position", p.position, file, where);
  if (fields & kVelocity) write_vec3(loc, "velocity", p.velocity, file, where);
  if (fields & kPressure) write_dataset<double>(loc, "pressure", p.pressure.data(), n, 0, file, where);
  if (fields & kKind) {
    static_assert(sizeof(Kind) == sizeof(std::uint8_t));
    std::vector<std::uint8_t> kinds(n);
    for (std::size_t i = 0; i < n; ++i) kinds[i] = static_cast<std::uint8_t>(p.kind[i]);
    write_dataset<std::uint8_t>(loc, "kind", kinds.data(), n, 0, file, where);
    QuietErrors quiet;
    const std::string path = join(where, "kind");
    H5Handle set = check_dataset(H5Dopen2(loc, "kind", H5P_DEFAULT), file, "writing " + path);
    write_string_attribute(set.get(), "kind_names", kind_names_csv(), file, path);
  }
  if (fields & kId) write_dataset<std::int64_t>(loc, "id", p.id.data(), n, 0, file, where);
  if (fields & kNormal) write_vec3(loc, "normal", p.normal, file, where);
  if (fields & kWallRef) write_dataset<std::int32_t>(loc, "wall_ref", p.wall_ref.data(), n, 0, file, where);
  if (fields & kBody) write_dataset<std::int32_t>(loc, "body", p.body.data(), n, 0, file, where);
}

void read_particle_fields(hid_t loc, std::string_view where, std::size_t n, Particles& p, const std::string& file) {
  p.resize(n);
  unflatten(read_dataset<double>(loc, "position", n, 3, file, where), p.position);
  unflatten(read_dataset<double>(loc, "velocity", n, 3, file, where), p.velocity);
  p.pressure = read_dataset<double>(loc, "pressure", n, 0, file, where);

  const std::string kind_path = join(where, "kind");
  const std::vector<std::uint8_t> kinds = read_dataset<std::uint8_t>(loc, "kind", n, 0, file, where);
  {
    QuietErrors quiet;
    H5Handle set = check_dataset(H5Dopen2(loc, "kind", H5P_DEFAULT), file, "reading " + kind_path);
    const std::string names = read_string_attribute(set.get(), "kind_names", file, kind_path);
    // Kinds are only ever appended: a file of an older build names a prefix of this build's list.
    const std::string_view current = kind_names_csv();
    if (!(current.substr(0, names.size()) == names && (names.size() == current.size() || current[names.size()] == ',')))
      refuse(file, kind_path + " numbers kinds as \"" + names + "\", this build expects \"" +
                       std::string(kind_names_csv()) + "\"");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (kinds[i] >= kKindCount)
      refuse(file, kind_path + "[" + std::to_string(i) + "] = " + std::to_string(kinds[i]) + " is not a kind");
    p.kind[i] = static_cast<Kind>(kinds[i]);
  }

  p.id = read_dataset<std::int64_t>(loc, "id", n, 0, file, where);
  unflatten(read_dataset<double>(loc, "normal", n, 3, file, where), p.normal);
  p.wall_ref = read_dataset<std::int32_t>(loc, "wall_ref", n, 0, file, where);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t r = p.wall_ref[i];
    if (r < -1 || (r >= 0 && static_cast<std::size_t>(r) >= n))
      refuse(file, join(where, "wall_ref") + "[" + std::to_string(i) + "] = " + std::to_string(r) +
                       " is neither -1 nor a particle index");
  }
  p.body = read_dataset<std::int32_t>(loc, "body", n, 0, file, where);
}

}  // namespace inundate::sim::io::detail
