#pragma once
// Scene nodes: reading the `scene` list (and `children`) through the node type table, and writing it.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <vector>

#include "inundate/scenarios/scenario.hpp"
#include "schema.hpp"
#include "source.hpp"

namespace inundate::scenarios {

// The keys every node has, whatever its type: type, name, transform, children.
const MapSchema& node_common_schema();

// The `scene` list: non-empty, with at least one water or sea node somewhere in it.
std::vector<SceneNode> read_scene(const Value& scene);
void write_nodes(YAML::Emitter& out, const std::vector<SceneNode>& nodes, int dimension);

// How paths name the element `index` of a list of named maps: its name if it has a usable one, else
// the index. Node paths leave out `children`: "scene.tank.gate".
std::string path_label(const YAML::Node& element, std::size_t index);

}  // namespace inundate::scenarios
