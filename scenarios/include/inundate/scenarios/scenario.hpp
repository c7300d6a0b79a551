#pragma once
// The scenario as plain structs: SI units, local Cartesian frame (2D: x horizontal, y up; 3D: z up).
// Produced by load_scenario() (scenario_loader.hpp); consumed by geometry/ (seeding) and tools/.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace inundate::scenarios {

using Vec = std::array<double, 3>;  // in 2D the third component is unused (0)

// Rotation: angles in degrees about x, y, z applied in that order (R = Rz * Ry * Rx).
// In 2D only the z angle (rotation in the x-y plane) is allowed.
struct Transform {
  Vec translation{0, 0, 0};
  Vec rotation_deg{0, 0, 0};
};

enum class NodeType { Group, Box, Polygon, Water };

// A box: axis-aligned in the node's own frame, from `min` to `max`.
//  - as a solid (`hollow: false`): the box volume is solid, wall layers fill it from its surface inward;
//  - as a tank (`hollow: true`): the box is the inner cavity; wall layers are placed outside it on every
//    face except those listed in `open_faces` (names: xmin xmax ymin ymax zmin zmax; 2D uses x and y).
struct BoxNode {
  Vec min{0, 0, 0};
  Vec max{0, 0, 0};
  bool hollow = false;
  std::vector<std::string> open_faces;
};

// A 2D solid polygon (counter-clockwise or clockwise; simple). Vertices in the node's own frame.
struct PolygonNode {
  std::vector<std::array<double, 2>> vertices;
};

// Water fills a box region (in the node's own frame) with fluid particles on the lattice.
struct WaterNode {
  Vec min{0, 0, 0};
  Vec max{0, 0, 0};
  Vec velocity{0, 0, 0};  // initial velocity
};

struct SceneNode {
  NodeType type = NodeType::Group;
  std::string name;  // optional; unique among siblings when given
  Transform transform;
  BoxNode box;
  PolygonNode polygon;
  WaterNode water;
  std::vector<SceneNode> children;
  int source_line = 0;  // 1-based line in the scenario file, for messages
};

enum class KernelType { WendlandC2, CubicSpline };

struct FluidSettings {
  double density = 1000.0;              // kg/m^3
  double kinematic_viscosity = 1.0e-6;  // m^2/s
};

struct SolverSettings {
  KernelType kernel = KernelType::WendlandC2;
  double h_over_dx = 1.3;               // smoothing length h / particle spacing (1.2 lets a still tank drift)
  double cfl = 0.2;                     // Δt ≤ cfl · h / |u|max
  double alpha = 0.01;                  // density-invariance relaxation in the PPE source, [0,1]
  double free_surface_beta = 0.97;      // n_i < beta · n0 → free surface
  double ppe_tolerance = 1.0e-6;        // relative residual |b − Ax|/|b|
  int ppe_max_iterations = 1000;
  bool shifting = true;
  double shifting_coefficient = 0.2;    // C_shift
  bool smagorinsky = false;
  double smagorinsky_cs = 0.12;
  bool kernel_gradient_correction = true;  // corrected difference-form pressure gradient (see README)
  double dt_max = 1.0e-2;               // upper bound on Δt (s)
  double dt_initial = 0.0;              // 0: chosen from the body-force limit
  int reorder_interval = 20;            // steps between reorders of particles by cell
};

enum class GaugeType { Front, WaterLevel, Pressure };

struct GaugeSpec {
  std::string name;
  GaugeType type = GaugeType::Pressure;
  Vec position{0, 0, 0};   // pressure: the point; water_level: x (2D) or (x, y) (3D); front: origin
  int axis = 0;            // front: 0 = x, 1 = y, 2 = z
  double direction = 1.0;  // front: +1 looks for the largest coordinate along axis, -1 the smallest
  int source_line = 0;
};

struct OutputSettings {
  double snapshot_interval = 0.05;  // s of simulated time; 0 = none but the last
  int checkpoint_interval = 200;    // steps; 0 = none
  std::vector<GaugeSpec> gauges;
  double gauge_interval = 0.0;      // s; 0 = every step
};

struct Scenario {
  std::string name;
  std::string source_file;  // the file it was loaded from
  int dimension = 2;
  double dx = 0.0;          // particle spacing (m), required
  double duration = 0.0;    // simulated seconds, required
  Vec gravity{0, 0, 0};     // default (0,-9.81) in 2D, (0,0,-9.81) in 3D
  FluidSettings fluid;
  SolverSettings solver;
  OutputSettings outputs;
  std::vector<SceneNode> scene;
};

}  // namespace inundate::scenarios
