#include "level_set.hpp"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>

#include <mutex>

namespace inundate::geometry {

struct LevelSet::Impl {
  openvdb::FloatGrid::Ptr grid;
  std::unique_ptr<openvdb::FloatGrid::ConstAccessor> accessor;
  std::vector<openvdb::FloatGrid::Ptr> parts;  // each mesh's own level set (kept when there are several)
  std::vector<openvdb::FloatGrid::ConstAccessor> part_accessors;
  std::vector<openvdb::BBoxd> part_bounds;  // world bounds of each part's active voxels
  double band = 0.0;  // distance returned beyond the band (outside: +, inside: −)
};

namespace {

void initialize_openvdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

openvdb::FloatGrid::Ptr mesh_level_set(const TriangleMesh& mesh, const openvdb::math::Transform& xform,
                                       int inside, int outside) {
  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) {
    points.emplace_back(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
  }
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  const std::vector<openvdb::Vec4I> no_quads;
  return openvdb::tools::meshToSignedDistanceField<openvdb::FloatGrid>(xform, points, triangles, no_quads,
                                                                        static_cast<float>(outside),
                                                                        static_cast<float>(inside));
}

}  // namespace

LevelSet::LevelSet(const std::vector<const TriangleMesh*>& meshes, double dx, int inside, int outside)
    : impl_(std::make_unique<Impl>()) {
  initialize_openvdb();
  // Voxel centres at (i + ½) dx: index-space integers map to the particle lattice.
  openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(dx);
  xform->postTranslate(openvdb::Vec3d(0.5 * dx));
  const float background = static_cast<float>(outside * dx);
  openvdb::FloatGrid::Ptr united;
  for (const TriangleMesh* mesh : meshes) {
    if (mesh == nullptr || mesh->triangles.empty()) continue;
    openvdb::FloatGrid::Ptr grid = mesh_level_set(*mesh, *xform, inside, outside);
    if (meshes.size() > 1) impl_->parts.push_back(grid->deepCopy());
    if (!united) {
      united = grid;
    } else {
      openvdb::tools::csgUnion(*united, *grid);
    }
  }
  if (!united) {
    united = openvdb::FloatGrid::create(background);
    united->setTransform(xform);
  }
  // min(φ) is the union's exact distance outside and wherever a part's own face is the union's surface; inside
  // two parts it may read a face hidden in the other (a building's walls below the ground, the shared wall of
  // touching buildings). LevelSetSolid corrects those points from the exterior distances. Re-distancing the
  // whole grid by fast sweeping (openvdb::tools::sdfToSdf) instead rounds exact depths and normals elsewhere
  // (measured on the box-building test: 436 of its wall normals off, sea volume −0.5%).
  united->setGridClass(openvdb::GRID_LEVEL_SET);
  impl_->band = background;
  impl_->grid = united;
  impl_->accessor = std::make_unique<openvdb::FloatGrid::ConstAccessor>(united->getConstAccessor());
  for (const auto& part : impl_->parts) {
    impl_->part_accessors.push_back(part->getConstAccessor());
    openvdb::CoordBBox box;
    part->tree().evalActiveVoxelBoundingBox(box);
    impl_->part_bounds.emplace_back(part->indexToWorld(box.min()), part->indexToWorld(box.max()));
  }
}

int LevelSet::parts_below(const sim::Vec3& x, double below, int enough) const {
  int count = 0;
  const openvdb::Vec3d world(x.x, x.y, x.z);
  for (std::size_t k = 0; k < impl_->parts.size() && count < enough; ++k) {
    if (!impl_->part_bounds[k].isInside(world)) continue;  // beyond the band: far outside that part
    const openvdb::Vec3d index = impl_->parts[k]->transform().worldToIndex(openvdb::Vec3d(x.x, x.y, x.z));
    if (openvdb::tools::BoxSampler::sample(impl_->part_accessors[k], index) < below) ++count;
  }
  return count;
}

LevelSet::~LevelSet() = default;
LevelSet::LevelSet(LevelSet&&) noexcept = default;
LevelSet& LevelSet::operator=(LevelSet&&) noexcept = default;

double LevelSet::distance(const sim::Vec3& x) const {
  const openvdb::Vec3d index = impl_->grid->transform().worldToIndex(openvdb::Vec3d(x.x, x.y, x.z));
  return static_cast<double>(openvdb::tools::BoxSampler::sample(*impl_->accessor, index));
}

bool LevelSet::empty() const { return impl_->grid->tree().activeVoxelCount() == 0; }

bool LevelSet::interior_bounds(sim::Vec3& lo, sim::Vec3& hi) const {
  openvdb::CoordBBox box;
  if (!impl_->grid->tree().evalActiveVoxelBoundingBox(box)) return false;
  const openvdb::Vec3d a = impl_->grid->indexToWorld(box.min()), b = impl_->grid->indexToWorld(box.max());
  lo = {a.x(), a.y(), a.z()};
  hi = {b.x(), b.y(), b.z()};
  return true;
}

std::size_t LevelSet::memory_bytes() const { return static_cast<std::size_t>(impl_->grid->memUsage()); }

}  // namespace inundate::geometry
