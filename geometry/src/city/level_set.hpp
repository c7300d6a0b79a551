#pragma once
// A narrow-band signed distance field (OpenVDB level set) of the union of closed triangle meshes, with
// voxel centres on the particle lattice x = (i + ½) Δx. Negative inside. OpenVDB stays in the .cpp.
#include <memory>
#include <vector>

#include "../gis/city_data.hpp"
#include "inundate/simulation/vec3.hpp"

namespace inundate::geometry {

class LevelSet {
 public:
  // `inside` and `outside`: the band's half widths in voxels (the distance is exact within them; beyond,
  // ±band). Each mesh is voxelised on its own and the results are united (CSG union), so overlapping
  // solids (a building standing in the terrain) keep exact distances.
  LevelSet(const std::vector<const TriangleMesh*>& meshes, double dx, int inside, int outside);
  ~LevelSet();
  LevelSet(LevelSet&&) noexcept;
  LevelSet& operator=(LevelSet&&) noexcept;

  // Trilinear sample of the union (min over the parts). Not thread-safe (cached accessors).
  double distance(const sim::Vec3& x) const;
  // How many parts have φ(x) < `below` (stops counting at `enough`).
  int parts_below(const sim::Vec3& x, double below, int enough) const;
  bool empty() const;
  // Bounds of the voxels inside the solids (world units); false when there are none.
  bool interior_bounds(sim::Vec3& lo, sim::Vec3& hi) const;
  std::size_t memory_bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inundate::geometry
