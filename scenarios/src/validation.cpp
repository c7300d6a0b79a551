#include "validation.hpp"

#include <algorithm>

#include "node_types.hpp"
#include "scalars.hpp"
#include "transforms.hpp"

namespace inundate::scenarios {

namespace {

void add_node_bounds(const SceneNode& node, std::vector<const Transform*>& chain, int dimension, Bounds& bounds) {
  chain.push_back(&node.transform);
  for (const Vec& point : node_type_entry(node.type).extent_points(node, dimension)) {
    bounds.add(apply_chain(chain, point));
  }
  for (const SceneNode& child : node.children) add_node_bounds(child, chain, dimension, bounds);
  chain.pop_back();
}

bool contains_water(const std::vector<SceneNode>& nodes) {
  return std::any_of(nodes.begin(), nodes.end(), [](const SceneNode& node) {
    return node.type == NodeType::Water || contains_water(node.children);
  });
}

}  // namespace

void Bounds::add(const Vec& point) {
  for (int axis = 0; axis < 3; ++axis) {
    low[axis] = empty ? point[axis] : std::min(low[axis], point[axis]);
    high[axis] = empty ? point[axis] : std::max(high[axis], point[axis]);
  }
  empty = false;
}

Bounds scene_bounds(const std::vector<SceneNode>& scene, int dimension) {
  Bounds bounds;
  std::vector<const Transform*> chain;
  for (const SceneNode& node : scene) add_node_bounds(node, chain, dimension, bounds);
  return bounds;
}

void check_scene_has_water(const Value& scene, const std::vector<SceneNode>& nodes) {
  if (contains_water(nodes)) return;
  scene.fail("the scene has no water node; expected at least one node of type water");
}

void check_dx_fits_domain(const MapView& top, const Scenario& scenario) {
  const Bounds bounds = scene_bounds(scenario.scene, scenario.dimension);
  if (bounds.empty) return;
  int narrowest = 0;
  for (int axis = 1; axis < scenario.dimension; ++axis) {
    if (bounds.high[axis] - bounds.low[axis] < bounds.high[narrowest] - bounds.low[narrowest]) narrowest = axis;
  }
  const double extent = bounds.high[narrowest] - bounds.low[narrowest];
  if (scenario.dx <= extent) return;
  const char axis_name[] = {static_cast<char>('x' + narrowest), '\0'};
  top.find("dx")->fail(format_number(scenario.dx) + " is larger than the domain: the bounding box of the scene is " +
                       format_number(extent) + " m along " + axis_name + "; expected dx <= " + format_number(extent));
}

}  // namespace inundate::scenarios
