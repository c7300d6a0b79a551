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

enum class NodeType { Group, Box, Polygon, Water, Terrain, Buildings, Mesh, Sea, Domain, Debris, Gauge, Clip, Bore, WaveMaker, Inflow, Outflow };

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

enum class GaugeType { Front, WaterLevel, Pressure, Depth, Velocity };

struct GaugeSpec {
  std::string name;
  GaugeType type = GaugeType::Pressure;
  Vec position{0, 0, 0};   // pressure, velocity: the point; water_level, depth: x (2D) or (x, y) (3D); front: origin
  int axis = 0;            // front: 0 = x, 1 = y, 2 = z
  double direction = 1.0;  // front: +1 looks for the largest coordinate along axis, -1 the smallest
  int source_line = 0;
};

// ---- City node types (issue 3). Horizontal coordinates of city data come from its CRS: every input is
// reprojected to the scenario's `crs` and shifted by `origin` into the local frame (x east, y north, z up;
// in a 2D scenario the local 3D frame is cut along `section`, see VerticalSection below). File paths are stored
// as written; relative ones resolve against the scenario file's folder (`resolve_path()`).

// Ground: a GDAL raster, or analytic. z_local = value + vertical_offset.
enum class TerrainSource { Raster, Plane, Slope };
enum class Sampling { Bilinear, Nearest };
struct TerrainNode {
  TerrainSource source = TerrainSource::Raster;
  std::string file;              // raster: any GDAL raster
  std::string source_crs;        // raster: CRS to assign when the file has none or a wrong one ("" = the file's)
  int band = 1;                  // raster band, 1-based
  Sampling sampling = Sampling::Bilinear;
  bool fill_nodata = false;      // nodata under the domain: fill by interpolation (true) or an error (false)
  double vertical_offset = 0.0;  // m, added to every elevation (datum shifts)
  // plane: z = elevation; slope: z = elevation + gradient · ((x, y) − at), in the local frame
  double elevation = 0.0;
  std::array<double, 2> at{0, 0};
  std::array<double, 2> gradient{0, 0};  // dz/dx, dz/dy
  double bottom = 0.0;           // 0: auto; else the depth (m) of solid kept below the lowest ground point
};

// Feature filters of an OGR vector source.
struct VectorFilter {
  std::string attribute;            // keep features whose `attribute` is one of `values` ("" = no filter)
  std::vector<std::string> values;
  std::optional<std::array<double, 4>> bbox;  // [xmin, ymin, xmax, ymax] in the local frame
  double min_area = 0.0;            // m²; smaller footprints are dropped
};

// How tall a footprint is. `solid`: the features are 3D solids / PolyhedralSurfaces (PLATEAU lod1Solid),
// used as they are; the other rules extrude 2D footprints from the ground under them.
enum class HeightRule { Attribute, Storeys, RoofElevation, Solid };
enum class BadHeight { Skip, Error };
struct BuildingsNode {
  std::string file;                   // any OGR vector source (GeoJSON, GeoPackage, Shapefile, CityGML, ...)
  std::string layer;                  // "" = the first layer
  std::string source_crs;             // "" = the layer's own CRS
  HeightRule height_rule = HeightRule::Attribute;
  std::string height_attribute = "height";  // attribute: height (m); storeys: storey count; roof_elevation: z
  double storey_height = 3.0;         // m, for `storeys`
  BadHeight bad_height = BadHeight::Skip;   // non-numeric, zero or negative heights: skip with a warning, or error
  std::string id_attribute;           // "" = the feature id (FID); named in messages and kept for exposure
  VectorFilter filter;
};

// A closed triangle mesh (OBJ, PLY, STL, OFF), vertices in the node's frame (after `scale`).
struct MeshNode {
  std::string file;
  double scale = 1.0;
  bool repair = true;  // try to close small holes / stitch borders; a mesh still open is an error
};

// A horizontal region: an axis-aligned box [min, max] in local (x, y) of the 3D frame (also in 2D scenarios,
// where the section cuts it) or a polygon; neither = everywhere.
struct Region {
  std::optional<std::array<double, 2>> min, max;
  std::vector<std::array<double, 2>> polygon;
  bool empty() const { return !min && polygon.empty(); }
};

// Water everywhere below `level` (local z; 2D: y) inside `region` and the domain, outside solids. A `bore`
// node has the same keys (stored in SceneNode::sea): a water body above the sea released at t = 0.
struct SeaNode {
  double level = 0.0;
  Region region;
  Vec velocity{0, 0, 0};
};

// The computational box, in the local frame; walls (solid layers outside the box) on the listed faces.
struct DomainNode {
  Vec min{0, 0, 0};
  Vec max{0, 0, 0};
  std::vector<std::string> walls;  // face names; default: every face but the top (ymax in 2D, zmax in 3D)
};

// A rigid debris body: its particles are tagged with a body id (bodies numbered in scene order from 0).
enum class DebrisShape { Box, Mesh, Cylinder };
// How a debris body meets the fluid. Resolved: a cluster of body particles, a moving wall in the PPE (two-way).
// Drag: a sub-resolution body without particles, moved by the drag and buoyancy of the local flow (one-way;
// simulation/bodies/drag_coupling.hpp); its contacts are the same ETI contacts. Auto: resolved when the body's
// smallest extent spans at least kResolvedDebrisSpacings particle spacings, drag otherwise.
enum class DebrisCoupling { Auto, Resolved, Drag };
inline constexpr double kResolvedDebrisSpacings = 4.0;
struct DebrisNode {
  DebrisShape shape = DebrisShape::Box;
  Vec min{0, 0, 0}, max{0, 0, 0};  // box
  std::string file;                // mesh
  Vec centre{0, 0, 0};             // cylinder: centre; axis along the node's z (3D), a disc in x–y in 2D
  double radius = 0.0;             // cylinder
  double height = 0.0;             // cylinder, 3D: length along the axis
  double density = 0.0;            // kg/m³; or mass (one of the two, > 0)
  double mass = 0.0;               // kg
  Vec velocity{0, 0, 0};
  Vec angular_velocity{0, 0, 0};   // rad/s
  std::string material = "default";
  DebrisCoupling coupling = DebrisCoupling::Auto;
  double drag_coefficient = 1.1;   // drag coupling: C_d on the submerged projected area
  double buoyant_fraction = 1.0;   // drag coupling: the part of the volume that displaces water (a car whose
                                   // cabin floods: less than 1)
};

// The smallest extent of a box or cylinder debris node (m; 2D: of its x–y section); NaN for a mesh (the caller
// measures the mesh).
double debris_smallest_extent(const DebrisNode& debris, int dimension);
// Whether the node is coupled as resolved particles at spacing dx (see DebrisCoupling), with `smallest_extent`
// from debris_smallest_extent or the mesh.
bool debris_resolved(const DebrisNode& debris, double smallest_extent, double dx);

// A gauge placed in the scene: `coordinates` says how `gauge.position` is given. `lonlat` is
// [longitude, latitude] (degrees, WGS 84) plus local z; `crs` is in the scenario CRS; `local` as other nodes.
enum class GaugeCoordinates { Local, Crs, LonLat };
struct GaugeNode {
  GaugeSpec gauge;
  GaugeCoordinates coordinates = GaugeCoordinates::Local;
};

// Restricts the data of its descendants (buildings, terrain, meshes) to a horizontal region.
struct ClipNode {
  Region region;
};

// A wave maker: a piston plate of wall particles (plus dummy layers behind them) that moves rigidly along
// `direction` by a prescribed displacement X(t) — a solitary wave (Goring 1978) or a CSV time series.
// The plate at rest: its front face (towards the water) lies at `position` along the direction axis and spans
// [position, position + size] across it; it is size[axis] thick behind that face (0: the solid layers the
// kernel support needs, ceil(2h/dx)·dx). The space it sweeps must be free of other solids.
enum class WaveMotion { Solitary, Csv };
enum class WaveInterpolation { Linear, Cubic };
struct WaveMakerNode {
  WaveMotion motion = WaveMotion::Solitary;
  Vec position{0, 0, 0};
  Vec size{0, 0, 0};
  int axis = 0;             // 0 = x, 1 = y (horizontal only)
  double sign = 1.0;        // +1: positive displacement moves the plate towards +axis (the water is on that side)
  double start_time = 0.0;  // s: the plate is still before
  // solitary
  double height = 0.0;                  // H (m), required
  std::optional<double> depth;          // d (m); none: the still-water depth in front of the plate, from the seed
  std::optional<double> crest_offset;   // x_c (m): the crest's distance behind the plate at start_time; none: 3.8/k
  // csv
  std::string file;                     // rows time,displacement (s after start_time, m)
  WaveInterpolation interpolation = WaveInterpolation::Linear;
};

// An open boundary on a vertical face of the domain (simulation/forcing/open_boundary.hpp), node types `inflow`
// and `outflow`. Inflow: the water level and the velocity into the domain are prescribed, as constants or a CSV
// time series (e.g. taken from a regional tsunami model at that boundary). Outflow: water leaves through the face;
// the buffer's pressure is hydrostatic under its own level (or under `level` when given).
struct OpenBoundaryNode {
  std::string face;                 // xmin or xmax (3D also ymin, ymax); not one of the domain's walls
  std::optional<double> level;      // local vertical coordinate of the water surface (inflow: required without file)
  double velocity = 0.0;            // inflow: m/s into the domain, normal to the face (negative: out)
  double tangential_velocity = 0.0; // inflow, 3D: m/s along the face (+y for x faces, +x for y faces)
  std::string file;                 // inflow: CSV rows time,level,velocity[,tangential_velocity] instead of constants
  double width = 0.0;               // m of buffer inside the face; 0: the kernel support rounded up to whole Δx, + Δx
};

struct SceneNode {
  NodeType type = NodeType::Group;
  std::string name;  // optional; unique among siblings when given
  Transform transform;
  BoxNode box;
  PolygonNode polygon;
  WaterNode water;
  TerrainNode terrain;
  BuildingsNode buildings;
  MeshNode mesh;
  SeaNode sea;
  DomainNode domain;
  DebrisNode debris;
  GaugeNode gauge;
  ClipNode clip;
  WaveMakerNode wave_maker;
  OpenBoundaryNode open_boundary;  // inflow, outflow
  std::vector<SceneNode> children;
  int source_line = 0;  // 1-based line in the scenario file, for messages
};

enum class KernelType { WendlandC2, CubicSpline };
// Particle shifting's strength: `Flow` scales C_shift by min(1, |u|max Δt/(0.01 cfl h)) (after Xu et al. 2009's
// U_max Δt), full once the fastest particle covers 1% of the CFL distance in a step, so that water at rest is not
// shifted; `Constant` applies C_shift h² ∇C in every step, as METHODS.md writes it.
enum class ShiftingScale { Flow, Constant };

// Bed friction on walls and terrain: `None` leaves the molecular no-slip viscous term alone (laminar, negligible
// at the scale of a city); `LogLaw` applies the wall shear stress of the rough-wall log law (README, Method).
enum class WallFriction { None, LogLaw };

// The pressure prescribed at the free-surface particles: `HalfSpacing`, the hydrostatic ρ0|g|Δx/2 at their centres,
// half a spacing below the surface the particles fill (so that pressures, wall loads and the forces on bodies are
// those of the water's real depth); `Zero`, p = 0 at the centres (the textbook condition: the pressures are then
// those of a level Δx/2 lower). The flow is the same with either: it sees differences of pressure only.
enum class FreeSurfacePressure { HalfSpacing, Zero };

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
  FreeSurfacePressure free_surface_pressure = FreeSurfacePressure::HalfSpacing;
  double ppe_tolerance = 1.0e-6;        // relative residual |b − Ax|/|b|
  int ppe_max_iterations = 1000;
  bool shifting = true;
  double shifting_coefficient = 0.2;    // C_shift
  ShiftingScale shifting_scale = ShiftingScale::Flow;
  bool smagorinsky = false;
  double smagorinsky_cs = 0.12;
  WallFriction wall_friction = WallFriction::None;  // bed friction on walls and terrain
  double wall_roughness = 0.0;          // equivalent sand roughness k_s (m) for log_law; 0 = smooth
  bool kernel_gradient_correction = true;  // corrected difference-form pressure gradient (see README)
  double collision_distance = 0.0;      // fluid pairs closer than this × dx collide inelastically; 0 = off
  bool hydrostatic_surface = false;     // free surface consistent with still water (shorelines; README)
  bool thin_layers = false;             // with hydrostatic_surface: films on walls as prescribed-pressure layers
  double numerical_viscosity = 0.0;     // m^2/s added to the viscosity between fluid particles
  double dt_max = 1.0e-2;               // upper bound on Δt (s)
  double dt_initial = 0.0;              // 0: chosen from the body-force limit
  int reorder_interval = 20;            // steps between reorders of particles by cell
};

// A transect: water-level gauges at `points` evenly spaced points on the horizontal line from `from` to `to`
// (one number per dimension, the vertical one ignored), both ends included; 0 points: one every 2 dx. In
// gauges.csv as columns NAME.000, NAME.001, ... (the first at `from`).
struct TransectSpec {
  std::string name;
  Vec from{0, 0, 0};
  Vec to{0, 0, 0};
  int points = 0;
  int source_line = 0;
};

// Inundation maps (outputs.maps): depth_max, arrival_time, ... on a horizontal grid (README, Outputs).
struct MapSettings {
  double cell = 0.0;                // m; 0 = 2·dx
  double arrival_threshold = 0.1;   // m: a cell is wet while its depth exceeds this
  int interval_steps = 1;           // update the maps every this many steps
};

struct OutputSettings {
  double snapshot_interval = 0.05;  // s of simulated time; 0 = none but the last
  bool surface_meshes = false;      // 3D: a free-surface mesh (PLY + OBJ) at every snapshot
  int checkpoint_interval = 200;    // steps; 0 = none
  std::vector<GaugeSpec> gauges;
  std::vector<TransectSpec> transects;
  double gauge_interval = 0.0;      // s; 0 = every step
  MapSettings maps;
};

// A 2D scenario of city data is the vertical section of the local 3D frame along the line from `from` to
// `to` (local x, y): 2D x = distance along the line from `from`, 2D y = local z.
struct VerticalSection {
  std::array<double, 2> from{0, 0};
  std::array<double, 2> to{0, 0};
};

// Restitution and friction of debris contacts (`contacts`, FORMAT.md): a default for every pair of materials and
// entries for named pairs. Material names are the debris nodes' `material`s and `walls` (the case's static solids:
// domain walls, tanks, ground, buildings).
struct ContactMaterialSettings {
  double restitution = 0.5;       // e ∈ [0, 1] (energy: W_r = e² W_c)
  double static_friction = 0.5;   // μ_s ≥ 0
  double kinetic_friction = 0.4;  // 0 ≤ μ_k ≤ μ_s
};
inline constexpr const char* kStaticMaterial = "walls";
struct ContactPairSpec {
  std::string name;
  std::vector<std::string> materials;  // two names (the same twice: a material against itself)
  ContactMaterialSettings material;
  int source_line = 0;
};
struct ContactSettings {
  ContactMaterialSettings fallback;  // the keys restitution, static_friction, kinetic_friction
  std::vector<ContactPairSpec> pairs;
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
  ContactSettings contacts;
  // City data (issue 3): the projected CRS (e.g. "EPSG:6677" or WKT) and the local origin in it (easting,
  // northing; local z = CRS height). Required when the scene has terrain, buildings or CRS/lon-lat gauges.
  std::string crs;
  std::array<double, 2> origin{0, 0};
  std::optional<VerticalSection> section;  // 2D only
  double particle_limit = 5.0e7;   // `build` refuses a larger particle estimate unless forced
};

// A file path of the scenario, absolute: relative paths resolve against the scenario file's folder.
std::string resolve_path(const Scenario& scenario, const std::string& path);

}  // namespace inundate::scenarios
