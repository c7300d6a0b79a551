#pragma once
// `--set path=value` applied to the YAML tree before it is read, so that override values are checked
// exactly like values in the file. The path scheme:
//   - map keys by name: dx, solver.cfl, fluid.density, outputs.gauge_interval
//   - vector components by index: gravity.1, transform.translation.0
//   - gauges by index or name: outputs.gauges.0.position.0, outputs.gauges.front_probe.position.0
//   - scene nodes by index or name, children selected directly below their parent (or through an
//     explicit `children`): scene.tank.max.0, scene.0.1.max.0, scene.0.children.1.max.0;
//     a key of the node wins over a child of the same name (reach that child through `children`);
//     the node's type may be named before its own keys, as in the struct: scene.tank.box.max.0
//   - other lists by index: scene.island.vertices.2.0, scene.tank.open_faces.0
// A key that the schema knows but the file lacks is created (maps empty, vectors from their defaults).
// Every path must end at a single value.
#include <yaml-cpp/yaml.h>

#include <vector>

#include "inundate/scenarios/scenario_loader.hpp"
#include "source.hpp"

namespace inundate::scenarios {

// `root` must be a map. Nodes that overrides create are recorded in `source` for messages.
void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides, Source& source);

}  // namespace inundate::scenarios
