#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetFilter.h>
#include <openvdb/tools/ParticlesToLevelSet.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <mutex>

#include "inundate/geometry/surface_mesh.hpp"

namespace inundate::geometry {
namespace {

// The fluid particles as OpenVDB's ParticlesToLevelSet wants them.
class FluidParticles {
 public:
  using PosType = openvdb::Vec3R;
  explicit FluidParticles(const sim::Particles& p) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == sim::Kind::Fluid) positions_.emplace_back(p.position[i].x, p.position[i].y, p.position[i].z);
  }
  std::size_t size() const { return positions_.size(); }
  void getPos(std::size_t n, PosType& xyz) const { xyz = positions_[n]; }

 private:
  std::vector<PosType> positions_;
};

}  // namespace

SurfaceMesh fluid_surface(const sim::Particles& particles, double dx) {
  SurfaceMesh mesh;
  if (particles.dimension != 3) return mesh;
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
  const FluidParticles fluid(particles);
  if (fluid.size() == 0) return mesh;
  const double voxel = 0.5 * dx, radius = 1.5 * dx;
  // Half width: the erosion (Δx = 2 voxels) plus the usual 3 voxels of band.
  openvdb::FloatGrid::Ptr grid = openvdb::createLevelSet<openvdb::FloatGrid>(voxel, 6.0f);
  openvdb::tools::ParticlesToLevelSet<openvdb::FloatGrid> raster(*grid);
  raster.setRmin(0.5);
  raster.rasterizeSpheres(fluid, radius);
  raster.finalize(true);
  openvdb::tools::LevelSetFilter<openvdb::FloatGrid> filter(*grid);
  filter.offset(static_cast<float>(radius - 0.5 * dx));  // positive offsets shrink the level set
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*grid, points, triangles, quads, 0.0, 0.0);
  mesh.vertices.reserve(points.size());
  for (const auto& v : points) mesh.vertices.push_back({v.x(), v.y(), v.z()});
  // OpenVDB's faces wind clockwise seen from outside; flip them so that normals point out of the water.
  for (const auto& t : triangles) mesh.triangles.push_back({t[0], t[2], t[1]});
  for (const auto& q : quads) mesh.quads.push_back({q[0], q[3], q[2], q[1]});
  return mesh;
}

}  // namespace inundate::geometry
