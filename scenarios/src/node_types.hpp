#pragma once
// The table of scene node types. A new type (terrain, buildings, mesh, ...) is one more entry here
// plus its struct in scenario.hpp; readers, writers, overrides and the domain check go through the table.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "inundate/scenarios/scenario.hpp"
#include "map_view.hpp"
#include "schema.hpp"

namespace inundate::scenarios {

struct NodeTypeEntry {
  std::string name;  // the `type:` value
  NodeType type = NodeType::Group;
  int only_in_dimension = 0;  // 0: 2D and 3D
  MapSchema schema;           // the keys this type adds to those every node has (type, name, transform, children)
  std::function<void(const MapView&, SceneNode&)> read;
  std::function<void(YAML::Emitter&, const SceneNode&, int dimension)> write;
  // Points in the node's own frame whose bounding box bounds the node; none for nodes without extent.
  std::function<std::vector<Vec>(const SceneNode&, int dimension)> extent_points;
};

const std::vector<NodeTypeEntry>& node_types();
const NodeTypeEntry* find_node_type(std::string_view name);
const NodeTypeEntry& node_type_entry(NodeType type);
std::vector<std::string> node_type_names();

}  // namespace inundate::scenarios
