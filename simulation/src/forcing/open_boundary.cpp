#include "inundate/simulation/forcing/open_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <unordered_set>

namespace inundate::sim::forcing {
namespace {

constexpr const char* kAxis[] = {"x", "y", "z"};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// Lattice indices j with (j + ½)Δx in [lo, hi].
std::int64_t first_site(double lo, double dx) { return static_cast<std::int64_t>(std::ceil(lo / dx - 0.5 - 1e-9)); }
std::int64_t last_site(double hi, double dx) { return static_cast<std::int64_t>(std::floor(hi / dx - 0.5 + 1e-9)); }

}  // namespace

OpenBoundaries::OpenBoundaries(std::vector<OpenFace> faces, const Particles& seeded, double dx, int dimension,
                               const Vec3& gravity, double density, double surface_pressure)
    : dx_(dx), dimension_(dimension), g_(norm(gravity)), density_(density), surface_pressure_(surface_pressure) {
  const int v = dimension - 1;
  for (OpenFace& spec : faces) {
    if (spec.axis < 0 || spec.axis >= v)
      throw std::invalid_argument(spec.name + ": the face's normal must be horizontal");
    if (!(spec.width >= dx))
      throw std::invalid_argument(spec.name + ": the buffer is " + number(spec.width) + " m wide; expected at least dx = " +
                                  number(dx) + " m (the kernel support, rounded up, is the default)");
    const double extent = spec.domain_max[spec.axis] - spec.domain_min[spec.axis];
    if (spec.width > 0.5 * extent)
      throw std::invalid_argument(spec.name + ": the buffer (" + number(spec.width) + " m) is wider than half the domain (" +
                                  number(extent) + " m along " + kAxis[spec.axis] + ")");
    Face f;
    f.spec = std::move(spec);
    f.tangential = dimension == 3 ? 1 - f.spec.axis : -1;
    f.jv0 = first_site(f.spec.domain_min[v], dx);
    f.nv = static_cast<int>(last_site(f.spec.domain_max[v], dx) - f.jv0 + 1);
    if (f.tangential >= 0) {
      f.jt0 = first_site(f.spec.domain_min[f.tangential], dx);
      f.nt = static_cast<int>(last_site(f.spec.domain_max[f.tangential], dx) - f.jt0 + 1);
    }
    if (f.nv <= 0 || f.nt <= 0) throw std::invalid_argument(f.spec.name + ": the face holds no lattice site");
    // The lattice slab nearest to the face, inside it: its distance from the face.
    const std::int64_t j = f.spec.inward > 0 ? first_site(f.spec.face, dx) : last_site(f.spec.face, dx);
    f.rear = std::max(0.0, f.spec.inward * ((static_cast<double>(j) + 0.5) * dx - f.spec.face));
    f.rear = std::fmod(f.rear, dx);
    faces_.push_back(std::move(f));
  }
  for (std::size_t a = 0; a < faces_.size(); ++a)
    for (std::size_t b = a + 1; b < faces_.size(); ++b) {
      const OpenFace &A = faces_[a].spec, &B = faces_[b].spec;
      if (A.axis != B.axis)
        throw std::invalid_argument(A.name + " and " + B.name + ": buffers on faces at right angles would share the "
                                    "domain's corner; expected open faces opposite each other");
      if (A.inward == B.inward) throw std::invalid_argument(A.name + " and " + B.name + ": the same face twice");
    }

  // Closed cells: a solid particle in the cell anywhere across the buffer (or half a cell beyond it), and every
  // cell below a closed one in its column (solids hold particles only in their outer layers).
  for (std::size_t i = 0; i < seeded.size(); ++i)
    next_id_ = std::max(next_id_, seeded.id[i] + 1);
  for (Face& f : faces_) {
    std::vector<std::uint8_t> closed(static_cast<std::size_t>(f.nt) * f.nv, 0);
    for (std::size_t i = 0; i < seeded.size(); ++i) {
      const Kind k = seeded.kind[i];
      if (k != Kind::Wall && k != Kind::Dummy) continue;
      const double xi = distance_inside(f, seeded.position[i]);
      if (xi < -0.5 * dx || xi > f.spec.width + 0.5 * dx) continue;
      const std::int64_t c = cell_of(f, seeded.position[i]);
      if (c >= 0) closed[static_cast<std::size_t>(c)] = 1;
    }
    f.open.assign(closed.size(), 1);
    std::size_t count = 0;
    for (int t = 0; t < f.nt; ++t) {
      int top_closed = -1;
      for (int jv = 0; jv < f.nv; ++jv)
        if (closed[static_cast<std::size_t>(t) * f.nv + jv]) top_closed = jv;
      for (int jv = 0; jv <= top_closed; ++jv) f.open[static_cast<std::size_t>(t) * f.nv + jv] = 0;
      for (int jv = top_closed + 1; jv < f.nv; ++jv) ++count;
    }
    if (count == 0)
      throw std::invalid_argument(f.spec.name + ": no lattice cell across the face is free of solids (a wall on that "
                                  "face, or solids filling it); expected water room at the face");
  }
}

std::size_t OpenBoundaries::open_cells(std::size_t f) const {
  return static_cast<std::size_t>(std::count(faces_[f].open.begin(), faces_[f].open.end(), std::uint8_t{1}));
}

double OpenBoundaries::distance_inside(const Face& f, const Vec3& x) const {
  return f.spec.inward * (x[f.spec.axis] - f.spec.face);
}

std::int64_t OpenBoundaries::cell_of(const Face& f, const Vec3& x) const {
  const int v = dimension_ - 1;
  const std::int64_t jv = static_cast<std::int64_t>(std::floor(x[v] / dx_)) - f.jv0;
  if (jv < 0 || jv >= f.nv) return -1;
  std::int64_t jt = 0;
  if (f.tangential >= 0) {
    jt = static_cast<std::int64_t>(std::floor(x[f.tangential] / dx_)) - f.jt0;
    if (jt < 0 || jt >= f.nt) return -1;
  }
  return jt * f.nv + jv;
}

int OpenBoundaries::face_of_buffer(const Vec3& x) const {
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    const double xi = distance_inside(faces_[k], x);
    if (xi >= 0.0 && xi < faces_[k].spec.width) return static_cast<int>(k);
  }
  return -1;
}

double OpenBoundaries::hydrostatic(double level, double z) const {
  // p = surface_pressure at the top row's centres, half a spacing below the level.
  return density_ * g_ * std::max(level - 0.5 * dx_ - z, 0.0) + surface_pressure_;
}

// u = U n_in + V t̂, hydrostatic pressure under the prescribed level.
void OpenBoundaries::set_inflow_state(const Face& f, Particles& p, std::size_t i, const InflowSample& s) const {
  Vec3 u{};
  u[f.spec.axis] = f.spec.inward * s.velocity;
  if (f.tangential >= 0) u[f.tangential] = s.tangential;
  p.velocity[i] = u;
  p.pressure[i] = hydrostatic(s.level, p.position[i][dimension_ - 1]);
}

// Zero-gradient outflow: per cell of the face the mean horizontal velocity of the fluid within 2Δx inside the
// buffer (else the column's mean, else at rest), its inward normal part dropped; hydrostatic pressure under the
// column's level: the highest water particle's top within the buffer and 2Δx beyond it, or the fixed level.
void OpenBoundaries::prepare_outflow(const Face& f, Particles& p) const {
  const int v = dimension_ - 1;
  const std::size_t cells = static_cast<std::size_t>(f.nt) * f.nv;
  std::vector<Vec3> cell_sum(cells), column_sum(static_cast<std::size_t>(f.nt));
  std::vector<int> cell_count(cells, 0), column_count(static_cast<std::size_t>(f.nt), 0);
  std::vector<double> top(static_cast<std::size_t>(f.nt), -std::numeric_limits<double>::infinity());
  const double band = f.spec.width + 2.0 * dx_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_water(i)) continue;
    const double xi = distance_inside(f, p.position[i]);
    if (xi < 0.0 || xi >= band) continue;
    const std::int64_t c = cell_of(f, p.position[i]);
    if (c < 0) continue;
    const std::size_t t = static_cast<std::size_t>(c / f.nv);
    top[t] = std::max(top[t], p.position[i][v] + 0.5 * dx_);
    if (p.kind[i] != Kind::Fluid || xi < f.spec.width) continue;
    Vec3 u = p.velocity[i];
    u[v] = 0.0;
    cell_sum[static_cast<std::size_t>(c)] += u;
    ++cell_count[static_cast<std::size_t>(c)];
    column_sum[t] += u;
    ++column_count[t];
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Open) continue;
    const double xi = distance_inside(f, p.position[i]);
    if (xi < 0.0 || xi >= f.spec.width) continue;
    const std::int64_t c = cell_of(f, p.position[i]);
    if (c < 0) continue;
    const std::size_t t = static_cast<std::size_t>(c / f.nv);
    Vec3 u{};
    if (cell_count[static_cast<std::size_t>(c)] > 0)
      u = cell_sum[static_cast<std::size_t>(c)] / cell_count[static_cast<std::size_t>(c)];
    else if (column_count[t] > 0)
      u = column_sum[t] / column_count[t];
    const double inward = f.spec.inward * u[f.spec.axis];
    if (inward > 0.0) u[f.spec.axis] = 0.0;  // an outflow never pushes water in
    p.velocity[i] = u;
    const double level = f.spec.level ? *f.spec.level : top[t];
    p.pressure[i] = hydrostatic(level, p.position[i][v]);
  }
}

void OpenBoundaries::prepare_step(Particles& p, double t, double dt) const {
  for (const Face& f : faces_) {
    if (f.spec.flow == OpenFlow::Outflow) {
      prepare_outflow(f, p);
      continue;
    }
    const InflowSample s = inflow_at(f.spec.inflow, t + 0.5 * dt);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::Open) continue;
      const double xi = distance_inside(f, p.position[i]);
      if (xi >= 0.0 && xi < f.spec.width) set_inflow_state(f, p, i, s);
    }
  }
}

// Every empty lattice cell of the inflow buffer below the level gets a particle; buffer particles whose cell
// lies wholly above the level go. Slabs sit at ξ = rear + kΔx.
void OpenBoundaries::fill_inflow(Face& f, Particles& p, const InflowSample& s) {
  const int v = dimension_ - 1;
  const std::int64_t cells = static_cast<std::int64_t>(f.nt) * f.nv;
  const int slabs = static_cast<int>(std::ceil((f.spec.width - f.rear) / dx_ - 1e-9));
  std::unordered_set<std::int64_t> occupied;
  std::vector<std::uint8_t> drop(p.size(), 0);
  bool any_drop = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Open) continue;
    const double xi = distance_inside(f, p.position[i]);
    if (xi < 0.0 || xi >= f.spec.width) continue;
    if (p.position[i][v] - 0.5 * dx_ > s.level) {
      drop[i] = 1;
      any_drop = true;
      ++f.removed;
      continue;
    }
    const std::int64_t c = cell_of(f, p.position[i]);
    if (c < 0) continue;
    const std::int64_t k = std::clamp<std::int64_t>(std::llround((xi - f.rear) / dx_), 0, slabs - 1);
    occupied.insert(k * cells + c);
  }
  if (any_drop) p.remove(drop);
  for (int k = 0; k < slabs; ++k) {
    const double xi = f.rear + k * dx_;
    for (std::int64_t c = 0; c < cells; ++c) {
      if (!f.open[static_cast<std::size_t>(c)]) continue;
      const std::int64_t jv = c % f.nv, jt = c / f.nv;
      Vec3 x{};
      x[v] = (static_cast<double>(f.jv0 + jv) + 0.5) * dx_;
      if (!(x[v] < s.level)) continue;
      if (occupied.count(k * cells + c)) continue;
      x[f.spec.axis] = f.spec.face + f.spec.inward * xi;
      if (f.tangential >= 0) x[f.tangential] = (static_cast<double>(f.jt0 + jt) + 0.5) * dx_;
      const std::size_t i = p.add(x, Kind::Open);
      p.id[i] = next_id_++;
      set_inflow_state(f, p, i, s);
      ++f.inserted;
    }
  }
}

void OpenBoundaries::attach(Particles& p, double t) {
  for (std::size_t i = 0; i < p.size(); ++i) next_id_ = std::max(next_id_, p.id[i] + 1);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid && face_of_buffer(p.position[i]) >= 0) {
      p.kind[i] = Kind::Open;
      p.velocity[i][dimension_ - 1] = 0.0;
    }
  for (Face& f : faces_)
    if (f.spec.flow == OpenFlow::Inflow) fill_inflow(f, p, inflow_at(f.spec.inflow, t));
  prepare_step(p, t, 0.0);
}

void OpenBoundaries::finish_step(Particles& p, double t, double dt) {
  const int v = dimension_ - 1;
  // 1. The buffers move by Δt at the velocities the step used (horizontal: buffer particles keep their height).
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Open) continue;
    Vec3 u = p.velocity[i];
    u[v] = 0.0;
    p.position[i] += u * dt;
  }
  // 2. Water behind a face leaves; buffer particles past the inner edge become fluid, fluid inside a buffer
  // becomes buffer.
  std::vector<std::uint8_t> drop(p.size(), 0);
  bool any_drop = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_water(i)) continue;
    bool behind = false;
    for (Face& f : faces_)
      if (distance_inside(f, p.position[i]) < 0.0) {
        behind = true;
        ++f.removed;
        break;
      }
    if (behind) {
      drop[i] = 1;
      any_drop = true;
      continue;
    }
    const int b = face_of_buffer(p.position[i]);
    if (p.kind[i] == Kind::Open && b < 0) {
      p.kind[i] = Kind::Fluid;
    } else if (p.kind[i] == Kind::Fluid && b >= 0) {
      p.kind[i] = Kind::Open;
      p.velocity[i][v] = 0.0;
    }
  }
  if (any_drop) p.remove(drop);
  // 3. The inflow slabs advance with the buffer; empty cells below the level are filled.
  for (Face& f : faces_) {
    if (f.spec.flow != OpenFlow::Inflow) continue;
    const InflowSample s = inflow_at(f.spec.inflow, t + 0.5 * dt);
    f.rear += s.velocity * dt;
    f.rear -= std::floor(f.rear / dx_) * dx_;
    if (f.rear >= dx_) f.rear = 0.0;  // rounding
    fill_inflow(f, p, inflow_at(f.spec.inflow, t + dt));
  }
}

std::int64_t OpenBoundaries::inserted() const {
  std::int64_t n = 0;
  for (const Face& f : faces_) n += f.inserted;
  return n;
}

std::int64_t OpenBoundaries::removed() const {
  std::int64_t n = 0;
  for (const Face& f : faces_) n += f.removed;
  return n;
}

std::vector<double> OpenBoundaries::state() const {
  std::vector<double> s{static_cast<double>(next_id_)};
  for (const Face& f : faces_) {
    s.push_back(f.rear);
    s.push_back(static_cast<double>(f.inserted));
    s.push_back(static_cast<double>(f.removed));
  }
  return s;
}

void OpenBoundaries::restore(const std::vector<double>& s) {
  if (s.size() != 1 + 3 * faces_.size())
    throw std::invalid_argument("the open-boundary state holds " + std::to_string(s.size()) + " numbers; " +
                                std::to_string(faces_.size()) + " open face(s) need " +
                                std::to_string(1 + 3 * faces_.size()));
  next_id_ = static_cast<std::int64_t>(s[0]);
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    faces_[k].rear = s[1 + 3 * k];
    faces_[k].inserted = static_cast<std::int64_t>(s[2 + 3 * k]);
    faces_[k].removed = static_cast<std::int64_t>(s[3 + 3 * k]);
  }
}

}  // namespace inundate::sim::forcing
