#include "scene_reader.hpp"

#include "map_view.hpp"
#include "node_types.hpp"
#include "scalars.hpp"
#include "settings_sections.hpp"
#include "suggestions.hpp"
#include "validation.hpp"

namespace inundate::scenarios {

namespace {

std::vector<SceneNode> read_nodes(const Value& list, const std::string& base_path);

Value entry_value(const Value& map, std::string_view key) {
  return Value(lookup(map.node(), key), map.child_path(key), map.where(), map.context());
}

const NodeTypeEntry& read_node_type(const Value& node) {
  const std::string expected = "one of " + join(node_type_names());
  const Value type = entry_value(node, "type");
  if (!type.node().IsDefined()) {
    node.context().source.fail(
        node.where(), type.path(),
        "missing required key 'type' in scene node " + node.path() + "; expected type: " + expected);
  }
  const std::string name = read_string(type);
  const NodeTypeEntry* entry = find_node_type(name);
  if (entry == nullptr) {
    type.fail("unknown node type '" + name + "'; " + did_you_mean_or_list(name, node_type_names(), "expected one of"));
  }
  if (entry->only_in_dimension != 0 && entry->only_in_dimension != node.dimension()) {
    type.fail(name + " nodes exist only in " + std::to_string(entry->only_in_dimension) +
              "D and this scenario has dimension " + std::to_string(node.dimension()) +
              "; expected dimension: " + std::to_string(entry->only_in_dimension) + ", or another node type");
  }
  return *entry;
}

std::vector<std::string> allowed_keys(const NodeTypeEntry& entry) {
  std::vector<std::string> keys = node_common_schema().names();
  for (const std::string& key : entry.schema.names()) keys.push_back(key);
  return keys;
}

SceneNode read_node(const Value& value) {
  if (!value.is_map()) value.fail("expected a scene node (a map with a 'type' key), got " + value.describe());
  const NodeTypeEntry& entry = read_node_type(value);
  const MapView map(value, allowed_keys(entry), "in " + entry.name + " node " + value.path());
  SceneNode node;
  node.type = entry.type;
  node.source_line = value.line();
  if (auto name = map.find("name")) node.name = read_path_name(*name);
  if (auto transform = map.find("transform")) transform_section().read(*transform, node.transform);
  entry.read(map, node);
  if (auto children = map.find("children")) node.children = read_nodes(*children, value.path());
  return node;
}

void check_unique_sibling_name(const Value& node_value, const SceneNode& node, const std::vector<SceneNode>& siblings) {
  if (node.name.empty()) return;
  for (const SceneNode& sibling : siblings) {
    if (sibling.name != node.name) continue;
    entry_value(node_value, "name")
        .fail("duplicate node name '" + node.name + "' (also on line " + std::to_string(sibling.source_line) +
              "); expected unique names among sibling nodes");
  }
}

std::vector<SceneNode> read_nodes(const Value& list, const std::string& base_path) {
  if (list.is_null()) return {};
  if (!list.is_list()) list.fail("expected a list of scene nodes, got " + list.describe());
  std::vector<SceneNode> nodes;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node element = list.node()[i];
    const Value value(element, base_path + "." + path_label(element, i), list.where(), list.context());
    SceneNode node = read_node(value);
    check_unique_sibling_name(value, node, nodes);
    nodes.push_back(std::move(node));
  }
  return nodes;
}

void write_node(YAML::Emitter& out, const SceneNode& node, int dimension) {
  const NodeTypeEntry& entry = node_type_entry(node.type);
  out << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << entry.name;
  if (!node.name.empty()) out << YAML::Key << "name" << YAML::Value << node.name;
  out << YAML::Key << "transform" << YAML::Value << YAML::BeginMap;
  transform_section().write(out, node.transform, dimension);
  out << YAML::EndMap;
  entry.write(out, node, dimension);
  if (!node.children.empty()) {
    out << YAML::Key << "children" << YAML::Value;
    write_nodes(out, node.children, dimension);
  }
  out << YAML::EndMap;
}

}  // namespace

const MapSchema& node_common_schema() {
  static const MapSchema schema{
      "in a scene node",
      {
          {"type", Shape::Scalar, true, "one of " + join(node_type_names())},
          {"name", Shape::Scalar, false, "a name without '.' that is not a number"},
          {"transform", Shape::Map, false, "a map with translation and rotation", &transform_section().schema()},
          {"children", Shape::NodeList, false, "a list of scene nodes"},
      }};
  return schema;
}

std::vector<SceneNode> read_scene(const Value& scene) {
  if (scene.is_null() || (scene.is_list() && scene.size() == 0)) {
    scene.fail("the scene is empty; expected a list of nodes with at least one water or sea node");
  }
  std::vector<SceneNode> nodes = read_nodes(scene, scene.path());
  check_scene_has_water(scene, nodes);
  return nodes;
}

void write_nodes(YAML::Emitter& out, const std::vector<SceneNode>& nodes, int dimension) {
  out << YAML::BeginSeq;
  for (const SceneNode& node : nodes) write_node(out, node, dimension);
  out << YAML::EndSeq;
}

std::string path_label(const YAML::Node& element, std::size_t index) {
  const YAML::Node name = lookup(element, "name");
  if (name.IsScalar() && is_path_name(name.Scalar())) return name.Scalar();
  return std::to_string(index);
}

}  // namespace inundate::scenarios
