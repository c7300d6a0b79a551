#include "validation.hpp"

#include <algorithm>
#include <functional>
#include <string>
#include <utility>

#include "node_types.hpp"
#include "scalars.hpp"
#include "scene_reader.hpp"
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
    return node.type == NodeType::Water || node.type == NodeType::Sea || node.type == NodeType::Bore ||
           contains_water(node.children);
  });
}

using NodeVisitor = std::function<void(const Value& value, const SceneNode& node)>;

// Every node with the value it was read from (paths as the scene reader gives them), in scene order.
void visit_nodes(const Value& list, const std::vector<SceneNode>& nodes, const NodeVisitor& visit) {
  for (std::size_t i = 0; i < nodes.size() && i < list.size(); ++i) {
    const YAML::Node element = list.node()[i];
    const Value value(element, list.path() + "." + path_label(element, i), list.where(), list.context());
    visit(value, nodes[i]);
    if (nodes[i].children.empty()) continue;
    const Value children(lookup(element, "children"), value.path(), value.where(), value.context());
    visit_nodes(children, nodes[i].children, visit);
  }
}

Value key_value(const Value& map, std::string_view key) {
  return Value(lookup(map.node(), key), map.child_path(key), map.where(), map.context());
}

// What needs the scenario's CRS, or "" for nothing.
std::string needs_crs(const SceneNode& node) {
  if (node.type == NodeType::Terrain && node.terrain.source == TerrainSource::Raster) {
    return "a terrain node with source: raster";
  }
  if (node.type == NodeType::Buildings) return "a buildings node";
  if (node.type == NodeType::Gauge && node.gauge.coordinates == GaugeCoordinates::Crs) {
    return "a gauge node with coordinates: crs";
  }
  if (node.type == NodeType::Gauge && node.gauge.coordinates == GaugeCoordinates::LonLat) {
    return "a gauge node with coordinates: lonlat";
  }
  return "";
}

// City data placed in the 3D local frame: a 2D scenario takes it along its `section`.
bool is_city_data(NodeType type) {
  return type == NodeType::Terrain || type == NodeType::Buildings || type == NodeType::Mesh ||
         type == NodeType::Sea || type == NodeType::Bore || type == NodeType::Clip;
}

bool needs_domain(NodeType type) {
  return type == NodeType::Terrain || type == NodeType::Buildings || type == NodeType::Mesh ||
         type == NodeType::Sea || type == NodeType::Bore;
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
  scene.fail("the scene has no water node; expected at least one node of type water or sea");
}

void check_city_scene(const MapView& top, const Scenario& scenario) {
  const auto scene = top.find("scene");
  if (!scene) return;
  std::vector<std::pair<Value, const SceneNode*>> nodes;
  visit_nodes(*scene, scenario.scene, [&](const Value& value, const SceneNode& node) { nodes.emplace_back(value, &node); });

  const SceneNode* domain = nullptr;
  for (const auto& [value, node] : nodes) {
    if (node->type != NodeType::Domain) continue;
    if (domain != nullptr) {
      value.fail("a second domain node (the first is on line " + std::to_string(domain->source_line) +
                 "); expected at most one domain node in the scene");
    }
    domain = node;
  }

  std::vector<std::pair<std::string, int>> gauges;  // name, line
  for (const GaugeSpec& gauge : scenario.outputs.gauges) gauges.emplace_back(gauge.name, gauge.source_line);
  for (const auto& [value, node] : nodes) {
    if (node->type != NodeType::Gauge) continue;
    for (const auto& [name, line] : gauges) {
      if (name != node->name) continue;
      key_value(value, "name").fail("duplicate gauge name '" + name + "' (also on line " + std::to_string(line) +
                                    "); expected unique gauge names across outputs.gauges and gauge nodes");
    }
    gauges.emplace_back(node->name, node->source_line);
  }

  for (const auto& [value, node] : nodes) {
    const std::string what = needs_crs(*node);
    if (what.empty() || !scenario.crs.empty()) continue;
    value.fail(what + " needs the scenario's CRS, and there is none; set crs: (an EPSG code or WKT) at the top level");
  }

  for (const auto& [value, node] : nodes) {
    if (scenario.dimension != 2 || scenario.section || !is_city_data(node->type)) continue;
    value.fail("a " + node_type_entry(node->type).name + " node in a 2D scenario needs the vertical section of the "
               "city it is cut along; set section: {from: [x, y], to: [x, y]} at the top level");
  }

  for (const auto& [value, node] : nodes) {
    if (domain != nullptr || !needs_domain(node->type)) continue;
    value.fail("a " + node_type_entry(node->type).name + " node needs a domain node to bound the simulation; "
               "expected a node of type domain in the scene");
  }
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
