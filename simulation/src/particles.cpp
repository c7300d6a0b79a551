#include "inundate/simulation/particles.hpp"

#include <algorithm>

namespace inundate::sim {

std::string_view kind_name(Kind k) {
  switch (k) {
    case Kind::Fluid: return "fluid";
    case Kind::Wall: return "wall";
    case Kind::Dummy: return "dummy";
    case Kind::Body: return "body";
    case Kind::Open: return "open";
  }
  return "unknown";
}

std::string_view kind_names_csv() { return "fluid,wall,dummy,body,open"; }

void Particles::resize(std::size_t n) {
  position.resize(n);
  velocity.resize(n);
  pressure.resize(n, 0.0);
  kind.resize(n, Kind::Fluid);
  id.resize(n, 0);
  normal.resize(n);
  wall_ref.resize(n, -1);
  body.resize(n, -1);
}

void Particles::reserve(std::size_t n) {
  position.reserve(n);
  velocity.reserve(n);
  pressure.reserve(n);
  kind.reserve(n);
  id.reserve(n);
  normal.reserve(n);
  wall_ref.reserve(n);
  body.reserve(n);
}

std::size_t Particles::add(const Vec3& x, Kind k, const Vec3& n, std::int32_t body_id) {
  const std::size_t i = size();
  position.push_back(x);
  velocity.push_back({});
  pressure.push_back(0.0);
  kind.push_back(k);
  id.push_back(static_cast<std::int64_t>(i));
  normal.push_back(n);
  wall_ref.push_back(-1);
  body.push_back(body_id);
  return i;
}

std::size_t Particles::count(Kind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

namespace {
template <class T>
void apply_order(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(v.size());
  for (std::size_t i = 0; i < order.size(); ++i) out[i] = v[order[i]];
  v.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  apply_order(position, order);
  apply_order(velocity, order);
  apply_order(pressure, order);
  apply_order(kind, order);
  apply_order(id, order);
  apply_order(normal, order);
  apply_order(body, order);
  // wall_ref holds indices: map old index -> new index.
  std::vector<std::int32_t> new_index(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) new_index[order[i]] = static_cast<std::int32_t>(i);
  std::vector<std::int32_t> ref(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::int32_t old = wall_ref[order[i]];
    ref[i] = old < 0 ? -1 : new_index[static_cast<std::size_t>(old)];
  }
  wall_ref.swap(ref);
}

void Particles::remove(const std::vector<std::uint8_t>& drop) {
  const std::size_t n = size();
  std::vector<std::int32_t> new_index(n, -1);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!drop[i]) new_index[i] = static_cast<std::int32_t>(kept++);
  if (kept == n) return;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t k = new_index[i];
    if (k < 0) continue;
    const auto o = static_cast<std::size_t>(k);
    position[o] = position[i];
    velocity[o] = velocity[i];
    pressure[o] = pressure[i];
    kind[o] = kind[i];
    id[o] = id[i];
    normal[o] = normal[i];
    body[o] = body[i];
    wall_ref[o] = wall_ref[i] < 0 ? -1 : new_index[static_cast<std::size_t>(wall_ref[i])];
  }
  resize(kept);
}

}  // namespace inundate::sim
