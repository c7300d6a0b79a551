// Scenario files: YAML -> Scenario (see scenarios/FORMAT.md for the full reference).
//
//   name: dam_break                 # string, required
//   dimension: 2                    # 2 or 3, required
//   dx: 0.01                        # particle spacing (m), required, > 0 and <= smallest scene extent
//   duration: 2.0                   # simulated seconds, required, > 0
//   gravity: [0, -9.81]             # one number per dimension; default (0,-9.81) / (0,0,-9.81)
//   fluid: {density: 1000, kinematic_viscosity: 1.0e-6}          # > 0, >= 0
//   solver:
//     kernel: wendland_c2           # wendland_c2 | cubic_spline
//     h_over_dx: 1.2                # [1, 2]
//     cfl: 0.2                      # (0, 1]
//     alpha: 0.01                   # [0, 1]
//     free_surface_beta: 0.97       # (0, 1)
//     free_surface_pressure: half_spacing   # half_spacing | zero
//     ppe_tolerance: 1.0e-6         # > 0
//     ppe_max_iterations: 1000      # integer >= 1
//     shifting: true                # bool
//     shifting_coefficient: 0.2     # >= 0
//     shifting_scale: flow          # flow | constant
//     smagorinsky: false            # bool
//     smagorinsky_cs: 0.12          # >= 0
//     wall_friction: none           # none | log_law
//     wall_roughness: 0             # m, >= 0 (equivalent sand roughness k_s; 0 = smooth)
//     kernel_gradient_correction: false
//     collision_distance: 0         # [0, 1] (x dx; 0 = off)
//     hydrostatic_surface: false    # bool (still water at a shoreline stays still)
//     thin_layers: false            # bool, needs hydrostatic_surface (films on walls: prescribed pressure)
//     numerical_viscosity: 0        # m^2/s, >= 0 (added to the viscosity between fluid particles)
//     dt_max: 0.01                  # > 0
//     dt_initial: 0                 # >= 0 and <= dt_max; 0 = from the body-force limit
//     reorder_interval: 20          # integer >= 1
//   outputs:
//     snapshot_interval: 0.05       # s, >= 0 (0 = only the last)
//     checkpoint_interval: 200      # steps, integer >= 0 (0 = none)
//     gauge_interval: 0             # s, >= 0 (0 = every step)
//     gauges:                       # name (required, unique), type: front|water_level|pressure (required),
//       - {name: toe, type: front, position: [0, 0], axis: x, direction: +1}   # position (required)
//   scene:                          # required, non-empty, at least one water (or sea) node
//     - type: box                   # group | box | polygon (2D only) | water
//       name: tank                  # optional, unique among siblings, no '.', not a number
//       transform: {translation: [0, 0], rotation: 0}   # p' = R p + t, R = Rz Ry Rx, degrees;
//                                                        # 2D: one number (about z) or [0, 0, z]
//       min: [0, 0]                 # box and water: min < max in every component
//       max: [3, 1]
//       hollow: true                # box: false = solid, true = a tank whose cavity is min..max
//       open_faces: [ymax]          # hollow boxes only: xmin xmax ymin ymax (zmin zmax in 3D)
//       children:                   # any node may have children; transforms compose (parent after child)
//         - {type: water, name: column, min: [0, 0], max: [1, 0.5], velocity: [0, 0]}
//         - {type: polygon, vertices: [[2, 0], [3, 0], [3, 0.3]]}   # >= 3 vertices enclosing an area
//
// City scenarios add `crs`, `origin: [e, n]`, `section: {from: [x, y], to: [x, y]}` (2D), `particle_limit`, and
// the node types domain, terrain, buildings, mesh, sea, bore, debris, gauge and clip (see FORMAT.md); any scenario
// may have wave_maker nodes (a piston plate moved by a solitary-wave or CSV displacement).
//
// Vectors have exactly `dimension` components (rotation lists always 3). Messages read
// "FILE:LINE:COL: KEY.PATH: what is wrong; what is expected", or "--set PATH: ..." for overrides.
#include "inundate/scenarios/scenario_loader.hpp"

#include <fstream>
#include <sstream>

#include "map_view.hpp"
#include "overrides.hpp"
#include "settings_sections.hpp"
#include "source.hpp"

namespace inundate::scenarios {

namespace {

void check_top_level_is_map(const YAML::Node& root, const Source& source) {
  const std::string keys = "name, dimension, dx, duration, scene";
  if (!root.IsDefined() || root.IsNull()) {
    source.fail(Location{1, 1, {}}, "", "the file has no scenario in it; expected a map with at least " + keys);
  }
  if (!root.IsMap()) {
    const YAML::Mark mark = root.Mark();
    source.fail(Location{mark.line + 1, mark.column + 1, {}}, "",
                "the top level is not a map; expected a map with at least " + keys);
  }
}

Scenario read_scenario(const YAML::Node& root, const Source& source) {
  ReadContext context{source};
  const Value top(root, "", Location{1, 1, {}}, context);
  const MapView map(top, scenario_section().schema().names(), scenario_section().schema().title);
  // Vectors are as long as the dimension, so it is read before everything else.
  context.dimension = read_dimension(map.require("dimension", "2 or 3"));
  Scenario scenario;
  scenario_section().read(map, scenario);
  return scenario;
}

std::string read_file_text(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw ScenarioError(file.string(), 0, 0, "", "cannot open the scenario file; expected a readable file");
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name,
                        const std::vector<Override>& overrides) {
  Source source(file_name);
  YAML::Node root = parse_yaml_text(yaml_text, source);
  check_top_level_is_map(root, source);
  apply_overrides(root, overrides, source);
  Scenario scenario = read_scenario(root, source);
  scenario.source_file = file_name;
  return scenario;
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  return parse_scenario(read_file_text(file), file.string(), overrides);
}

}  // namespace inundate::scenarios
