#pragma once
// Particle data in structure-of-arrays form: one array per field, all of the same length.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "inundate/simulation/vec3.hpp"

namespace inundate::sim {

// Particle kinds. Values are stored in files (run.h5, checkpoint.h5, case.h5): never renumber.
enum class Kind : std::uint8_t {
  Fluid = 0,
  Wall = 1,   // solid particles next to the fluid: take part in the pressure Poisson equation
  Dummy = 2,  // deeper solid layers: fill the kernel support, pressure taken from a wall particle
  Body = 3,   // rigid debris body particles (moving walls)
  // Open-boundary buffer particles (inflow/outflow faces, forcing/open_boundary.hpp): water whose velocity and
  // pressure are prescribed. The PPE takes their pressure as a Dirichlet value; they carry their velocity into
  // the fluid's divergence; they become fluid when they leave the buffer inwards.
  Open = 4,
};
inline constexpr int kKindCount = 5;
std::string_view kind_name(Kind k);
// "fluid,wall,dummy,body,open": stored as an attribute next to every `kind` dataset.
std::string_view kind_names_csv();

struct Particles {
  int dimension = 2;  // 2 or 3; in 2D the z components are zero and y is vertical

  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<double> pressure;
  std::vector<Kind> kind;
  std::vector<std::int64_t> id;        // stable id, survives reordering
  std::vector<Vec3> normal;            // outward wall normal (zero for fluid)
  std::vector<std::int32_t> wall_ref;  // dummy -> index of the wall particle it takes pressure from, else -1
  std::vector<std::int32_t> body;      // debris body id, -1 when none

  std::size_t size() const { return position.size(); }
  void resize(std::size_t n);
  void reserve(std::size_t n);
  // Appends one particle; returns its index. Id defaults to the index.
  std::size_t add(const Vec3& x, Kind k, const Vec3& n = {}, std::int32_t body_id = -1);
  std::size_t count(Kind k) const;
  // Water particles: fluid and open-boundary buffer particles.
  bool is_water(std::size_t i) const { return kind[i] == Kind::Fluid || kind[i] == Kind::Open; }

  // Removes the particles with drop[i] != 0, keeping the order of the others, and remaps wall_ref (a reference
  // to a removed particle becomes -1).
  void remove(const std::vector<std::uint8_t>& drop);

  // Reorders all arrays by `order` (new index i takes old index order[i]) and remaps wall_ref.
  void permute(const std::vector<std::uint32_t>& order);
};

}  // namespace inundate::sim
