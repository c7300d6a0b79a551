#pragma once
// Checks that involve more than one map of the scenario.
#include <vector>

#include "inundate/scenarios/scenario.hpp"
#include "map_view.hpp"
#include "source.hpp"

namespace inundate::scenarios {

// The world-frame bounding box of every node with an extent (transforms applied).
struct Bounds {
  Vec low{0, 0, 0};
  Vec high{0, 0, 0};
  bool empty = true;

  void add(const Vec& point);
};

Bounds scene_bounds(const std::vector<SceneNode>& scene, int dimension);

// `scene` is the value the nodes were read from, for the message.
// ... or sea node.
void check_scene_has_water(const Value& scene, const std::vector<SceneNode>& nodes);

// The checks of city scenes: at most one domain node, and one when there is city data or sea; gauge names unique
// across outputs.gauges and gauge nodes; `crs` set when raster terrain, buildings or crs/lonlat gauges need it;
// `section` set in 2D when there is city data (terrain, buildings, mesh, sea, clip).
void check_city_scene(const MapView& top, const Scenario& scenario);

// dx may not exceed the smallest extent of the scene's bounding box. `top` is the top-level map.
void check_dx_fits_domain(const MapView& top, const Scenario& scenario);

}  // namespace inundate::scenarios
