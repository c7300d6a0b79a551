#include "settings_sections.hpp"

#include "contact_settings.hpp"

#include <cmath>

#include "scene_reader.hpp"
#include "validation.hpp"

namespace inundate::scenarios {

namespace {

Choices<KernelType> kernels() {
  return {{"wendland_c2", KernelType::WendlandC2}, {"cubic_spline", KernelType::CubicSpline}};
}

Choices<ShiftingScale> shifting_scales() {
  return {{"flow", ShiftingScale::Flow}, {"constant", ShiftingScale::Constant}};
}

Choices<WallFriction> wall_frictions() {
  return {{"none", WallFriction::None}, {"log_law", WallFriction::LogLaw}};
}

Choices<FreeSurfacePressure> free_surface_pressures() {
  return {{"half_spacing", FreeSurfacePressure::HalfSpacing}, {"zero", FreeSurfacePressure::Zero}};
}

Choices<GaugeType> gauge_types() {
  return {{"front", GaugeType::Front},
          {"water_level", GaugeType::WaterLevel},
          {"pressure", GaugeType::Pressure},
          {"depth", GaugeType::Depth},
          {"velocity", GaugeType::Velocity}};
}

Choices<int> axes() { return {{"x", 0}, {"y", 1}, {"z", 2}}; }

Field<Scenario> scenario_name_field() {
  Field<Scenario> field = string_field("name", &Scenario::name, Need::Required);
  field.shape.expected = "a non-empty string";
  field.read = [](const Value& value, Scenario& scenario) {
    scenario.name = read_string(value);
    if (scenario.name.empty()) value.fail("the name is empty; expected a non-empty string");
  };
  return field;
}

Field<Scenario> dimension_field() {
  Field<Scenario> field;
  field.shape = {"dimension", Shape::Scalar, true, "2 or 3"};
  field.read = [](const Value& value, Scenario& scenario) { scenario.dimension = read_dimension(value); };
  field.write = [](YAML::Emitter& out, const Scenario& scenario, int) { emit_integer(out, scenario.dimension); };
  return field;
}

Field<Scenario> scene_field() {
  Field<Scenario> field;
  field.shape = {"scene", Shape::NodeList, true, "a list of scene nodes"};
  field.read = [](const Value& value, Scenario& scenario) { scenario.scene = read_scene(value); };
  field.write = [](YAML::Emitter& out, const Scenario& scenario, int dimension) {
    write_nodes(out, scenario.scene, dimension);
  };
  return field;
}

void check_unique_gauge_names(const Value& gauge, const std::vector<GaugeSpec>& earlier, const std::string& name) {
  for (const GaugeSpec& other : earlier) {
    if (other.name != name) continue;
    const Value name_value(lookup(gauge.node(), "name"), gauge.child_path("name"), gauge.where(), gauge.context());
    name_value.fail("duplicate gauge name '" + name + "' (also on line " + std::to_string(other.source_line) +
                    "); expected unique gauge names");
  }
}

std::vector<GaugeSpec> read_gauges(const Value& list) {
  if (list.is_null()) return {};
  if (!list.is_list()) list.fail("expected a list of gauges (maps with name, type, position), got " + list.describe());
  std::vector<GaugeSpec> gauges;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Value gauge(list.node()[i], list.child_path(path_label(list.node()[i], i)), list.where(), list.context());
    if (!gauge.is_map()) gauge.fail("expected a gauge (a map with name, type, position), got " + gauge.describe());
    GaugeSpec spec;
    gauge_section().read(MapView(gauge, gauge_section().schema().names(), "in gauge " + gauge.path()), spec);
    spec.source_line = gauge.line();
    check_unique_gauge_names(gauge, gauges, spec.name);
    gauges.push_back(spec);
  }
  return gauges;
}

void write_gauges(YAML::Emitter& out, const std::vector<GaugeSpec>& gauges, int dimension) {
  write_section_list(out, gauges, gauge_section(), dimension);  // "gauges: []" when empty
}

Field<OutputSettings> gauges_field() {
  Field<OutputSettings> field;
  field.shape = {"gauges", Shape::NamedList, false, "a list of gauges", &gauge_section().schema()};
  field.read = [](const Value& value, OutputSettings& outputs) { outputs.gauges = read_gauges(value); };
  field.write = [](YAML::Emitter& out, const OutputSettings& outputs, int dimension) {
    write_gauges(out, outputs.gauges, dimension);
  };
  return field;
}

std::vector<TransectSpec> read_transects(const Value& list, const std::vector<GaugeSpec>& gauges) {
  if (list.is_null()) return {};
  if (!list.is_list()) list.fail("expected a list of transects (maps with name, from, to), got " + list.describe());
  std::vector<TransectSpec> transects;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Value entry(list.node()[i], list.child_path(path_label(list.node()[i], i)), list.where(), list.context());
    if (!entry.is_map()) entry.fail("expected a transect (a map with name, from, to), got " + entry.describe());
    TransectSpec spec;
    transect_section().read(MapView(entry, transect_section().schema().names(), "in transect " + entry.path()), spec);
    spec.source_line = entry.line();
    const Value name(lookup(entry.node(), "name"), entry.child_path("name"), entry.where(), entry.context());
    for (const TransectSpec& other : transects)
      if (other.name == spec.name)
        name.fail("duplicate transect name '" + spec.name + "' (also on line " + std::to_string(other.source_line) +
                  "); expected unique transect names");
    for (const GaugeSpec& g : gauges)
      if (g.name == spec.name)
        name.fail("transect name '" + spec.name + "' is also a gauge's (line " + std::to_string(g.source_line) +
                  "); expected a name of its own");
    transects.push_back(spec);
  }
  return transects;
}

Field<OutputSettings> transects_field() {
  Field<OutputSettings> field;
  field.shape = {"transects", Shape::NamedList, false, "a list of transects", &transect_section().schema()};
  // Read after `gauges` (the table's order), whose names it must not repeat.
  field.read = [](const Value& value, OutputSettings& outputs) {
    outputs.transects = read_transects(value, outputs.gauges);
  };
  field.write = [](YAML::Emitter& out, const OutputSettings& outputs, int dimension) {
    write_section_list(out, outputs.transects, transect_section(), dimension);
  };
  field.written_if = [](const OutputSettings& outputs) { return !outputs.transects.empty(); };
  return field;
}

void check_transect(const MapView& map, const TransectSpec& t) {
  const int horizontal = map.value().dimension() - 1;
  bool same = true;
  for (int a = 0; a < horizontal; ++a) same = same && t.from[a] == t.to[a];
  if (same) map.find("to")->fail("to is the same horizontal point as from; expected a line of some length");
  if (t.points == 1) map.find("points")->fail("1 point is not a line; expected 0 (one every 2 dx) or at least 2");
}

Field<GaugeSpec> direction_field() {
  Field<GaugeSpec> field;
  field.shape = {"direction", Shape::Scalar, false, "+1 or -1"};
  field.read = [](const Value& value, GaugeSpec& gauge) {
    gauge.direction = read_number(value);
    if (gauge.direction != 1.0 && gauge.direction != -1.0) {
      value.fail(value.scalar() + " is not a direction; expected +1 (largest coordinate) or -1 (smallest)");
    }
  };
  field.write = [](YAML::Emitter& out, const GaugeSpec& gauge, int) { emit_number(out, gauge.direction); };
  return field;
}

void check_gauge_axis(const MapView& map, const GaugeSpec& gauge) {
  if (gauge.axis < map.value().dimension()) return;
  map.find("axis")->fail("axis z does not exist in 2D; expected x or y");
}

Field<Transform> rotation_field() {
  Field<Transform> field;
  field.shape.name = "rotation";
  field.shape.shape = Shape::ScalarOrVector;
  field.shape.expected = "degrees about x, y, z (a list of 3), or in 2D one number about z";
  field.shape.default_vector = three_zeros;
  field.read = [](const Value& value, Transform& transform) {
    transform.rotation_deg = read_about_axes(value, {"degrees", "rotate", "angle"});
  };
  field.write = [](YAML::Emitter& out, const Transform& transform, int dimension) {
    write_about_axes(out, transform.rotation_deg, dimension);
  };
  return field;
}

void check_initial_time_step(const MapView& map, const SolverSettings& solver) {
  if (solver.thin_layers && !solver.hydrostatic_surface)
    map.find("thin_layers")->fail("thin_layers needs hydrostatic_surface: true (it changes that option's free surface)");
  if (solver.dt_initial <= solver.dt_max) return;
  map.find("dt_initial")
      ->fail("dt_initial (" + format_number(solver.dt_initial) + ") is larger than dt_max (" +
             format_number(solver.dt_max) + "); expected 0 <= dt_initial <= dt_max");
}

Choices<GaugeCoordinates> gauge_coordinates() {
  return {{"local", GaugeCoordinates::Local}, {"crs", GaugeCoordinates::Crs}, {"lonlat", GaugeCoordinates::LonLat}};
}

// Local positions have one number per dimension; crs and lonlat ones are a horizontal point of the CRS (or
// WGS 84) plus local z, three numbers in 2D too (the point is projected onto the section).
Field<GaugeNode> gauge_node_position_field() {
  Field<GaugeNode> field;
  field.shape = {"position",
                 Shape::Vector,
                 true,
                 "a list of one number per dimension (coordinates crs: [easting, northing, z], lonlat: [longitude, "
                 "latitude, z])",
                 nullptr,
                 zeros};
  field.read = [](const Value& value, GaugeNode& node) {
    switch (node.coordinates) {
      case GaugeCoordinates::Local:
        node.gauge.position = read_vector(value, value.dimension(), "one per dimension");
        return;
      case GaugeCoordinates::Crs:
        node.gauge.position = read_vector(value, 3, "easting, northing, z for coordinates: crs");
        return;
      case GaugeCoordinates::LonLat:
        node.gauge.position = read_vector(value, 3, "longitude, latitude, z for coordinates: lonlat");
        return;
    }
  };
  field.write = [](YAML::Emitter& out, const GaugeNode& node, int dimension) {
    emit_vector(out, node.gauge.position, node.coordinates == GaugeCoordinates::Local ? dimension : 3);
  };
  return field;
}

void check_gauge_node(const MapView& map, const GaugeNode& node) {
  check_gauge_axis(map, node.gauge);
  if (node.coordinates != GaugeCoordinates::LonLat) return;
  const Value position = *map.find("position");
  if (std::abs(node.gauge.position[0]) > 180.0) {
    position.element(0).fail("longitude " + format_number(node.gauge.position[0]) +
                             " is out of range; allowed: -180 <= longitude <= 180 (degrees)");
  }
  if (std::abs(node.gauge.position[1]) > 90.0) {
    position.element(1).fail("latitude " + format_number(node.gauge.position[1]) +
                             " is out of range; allowed: -90 <= latitude <= 90 (degrees)");
  }
}

Field<Scenario> crs_field() {
  Field<Scenario> field = string_field("crs", &Scenario::crs);
  field.shape.expected = "an EPSG code (EPSG:6677) or WKT";
  field.read = [](const Value& value, Scenario& scenario) {
    scenario.crs = read_string(value);
    if (scenario.crs.empty()) value.fail("the crs is empty; expected an EPSG code (EPSG:6677) or WKT, or no crs key");
  };
  field.written_if = [](const Scenario& scenario) { return !scenario.crs.empty(); };
  return field;
}

void check_vertical_section(const MapView& map, const VerticalSection& section) {
  if (section.from != section.to) return;
  map.find("to")->fail("to is the same point as from; expected two different points [x, y] (the section is the "
                       "vertical plane through them)");
}

const Section<VerticalSection>& vertical_section_section() {
  static const Section<VerticalSection> section(
      "in section",
      {
          point2_field("from", &VerticalSection::from, "x, y", Need::Required),
          point2_field("to", &VerticalSection::to, "x, y", Need::Required),
      },
      check_vertical_section);
  return section;
}

Field<Scenario> vertical_section_field() {
  Field<Scenario> field = optional_section_field("section", &Scenario::section, vertical_section_section());
  field.shape.expected = "a map {from: [x, y], to: [x, y]}";
  field.read = [](const Value& value, Scenario& scenario) {
    if (value.dimension() != 2) {
      value.fail("a section applies only to 2D scenarios (it is the vertical cut of the 3D city that a 2D scenario "
                 "simulates); expected no section with dimension: " +
                 std::to_string(value.dimension()));
    }
    VerticalSection section;
    vertical_section_section().read(value, section);
    scenario.section = section;
  };
  return field;
}

void check_scenario(const MapView& map, const Scenario& scenario) {
  check_city_scene(map, scenario);
  check_dx_fits_domain(map, scenario);
}

}  // namespace

std::vector<double> three_zeros(int) { return {0.0, 0.0, 0.0}; }

// In 2D only the z component: one number, or three with the x and y components 0.
Vec read_about_axes(const Value& value, const AxesWords& words) {
  const std::string unit = words.unit;
  if (value.dimension() == 3) return read_vector(value, 3, unit + " about x, y and z");
  if (value.is_scalar()) return Vec{0, 0, read_number(value)};
  if (!value.is_list() || value.size() != 3) {
    value.fail("expected a single number (" + unit + " about z) or a list of 3 numbers with x and y 0, got " +
               value.describe());
  }
  const Vec components = read_vector(value, 3);
  for (std::size_t axis = 0; axis < 2; ++axis) {
    if (components[axis] != 0.0) {
      value.element(axis).fail(std::string("a 2D scenario can only ") + words.verb +
                               " about z; expected 0 here (or a single number, the " + words.noun + " about z)");
    }
  }
  return components;
}

void write_about_axes(YAML::Emitter& out, const Vec& components, int dimension) {
  if (dimension == 2 && components[0] == 0.0 && components[1] == 0.0) {
    emit_number(out, components[2]);
  } else {
    emit_vector(out, components, 3);
  }
}

std::vector<double> default_gravity(int dimension) {
  if (dimension == 3) return {0.0, 0.0, -9.81};
  return {0.0, -9.81};
}

int read_dimension(const Value& value) {
  const int dimension = read_integer(value, Range::any(), "dimension");
  if (dimension != 2 && dimension != 3) value.fail(value.scalar() + " is not allowed; expected dimension 2 or 3");
  return dimension;
}

const Section<Scenario>& scenario_section() {
  static const Section<Scenario> section(
      "at the top level",
      {
          scenario_name_field(),
          dimension_field(),
          number_field("dx", &Scenario::dx, Range::positive(), Need::Required),
          number_field("duration", &Scenario::duration, Range::positive(), Need::Required),
          vector_field("gravity", &Scenario::gravity, default_gravity),
          crs_field(),
          point2_field("origin", &Scenario::origin, "easting, northing"),
          vertical_section_field(),
          number_field("particle_limit", &Scenario::particle_limit, Range::positive()),
          section_field("fluid", &Scenario::fluid, fluid_section()),
          section_field("solver", &Scenario::solver, solver_section()),
          section_field("outputs", &Scenario::outputs, outputs_section()),
          scene_field(),
          contacts_field(),
      },
      check_scenario);
  return section;
}

const Section<FluidSettings>& fluid_section() {
  static const Section<FluidSettings> section(
      "in fluid", {
                      number_field("density", &FluidSettings::density, Range::positive()),
                      number_field("kinematic_viscosity", &FluidSettings::kinematic_viscosity, Range::non_negative()),
                  });
  return section;
}

const Section<SolverSettings>& solver_section() {
  using S = SolverSettings;
  static const Section<S> section(
      "in solver",
      {
          choice_field("kernel", &S::kernel, kernels()),
          number_field("h_over_dx", &S::h_over_dx, Range::closed(1, 2)),
          number_field("cfl", &S::cfl, Range::open_closed(0, 1)),
          number_field("alpha", &S::alpha, Range::closed(0, 1)),
          number_field("free_surface_beta", &S::free_surface_beta, Range::open(0, 1)),
          choice_field("free_surface_pressure", &S::free_surface_pressure, free_surface_pressures()),
          number_field("ppe_tolerance", &S::ppe_tolerance, Range::positive()),
          integer_field("ppe_max_iterations", &S::ppe_max_iterations, Range::at_least(1)),
          bool_field("shifting", &S::shifting),
          number_field("shifting_coefficient", &S::shifting_coefficient, Range::non_negative()),
          choice_field("shifting_scale", &S::shifting_scale, shifting_scales()),
          bool_field("smagorinsky", &S::smagorinsky),
          number_field("smagorinsky_cs", &S::smagorinsky_cs, Range::non_negative()),
          choice_field("wall_friction", &S::wall_friction, wall_frictions()),
          number_field("wall_roughness", &S::wall_roughness, Range::non_negative()),
          bool_field("kernel_gradient_correction", &S::kernel_gradient_correction),
          number_field("collision_distance", &S::collision_distance, Range::closed(0, 1)),
          bool_field("hydrostatic_surface", &S::hydrostatic_surface),
          bool_field("thin_layers", &S::thin_layers),
          number_field("numerical_viscosity", &S::numerical_viscosity, Range::non_negative()),
          number_field("dt_max", &S::dt_max, Range::positive()),
          number_field("dt_initial", &S::dt_initial, Range::non_negative()),
          integer_field("reorder_interval", &S::reorder_interval, Range::at_least(1)),
      },
      check_initial_time_step);
  return section;
}

const Section<MapSettings>& maps_section() {
  using M = MapSettings;
  static const Section<M> section(
      "in outputs.maps", {
                             number_field("cell", &M::cell, Range::non_negative()),
                             number_field("arrival_threshold", &M::arrival_threshold, Range::non_negative()),
                             integer_field("interval_steps", &M::interval_steps, Range::at_least(1)),
                         });
  return section;
}

const Section<OutputSettings>& outputs_section() {
  using O = OutputSettings;
  static const Section<O> section(
      "in outputs", {
                        number_field("snapshot_interval", &O::snapshot_interval, Range::non_negative()),
                        integer_field("checkpoint_interval", &O::checkpoint_interval, Range::non_negative()),
                        number_field("gauge_interval", &O::gauge_interval, Range::non_negative()),
                        gauges_field(),
                        transects_field(),
                        section_field("maps", &O::maps, maps_section()),
                        bool_field("surface_meshes", &O::surface_meshes),
                    });
  return section;
}

const Section<GaugeSpec>& gauge_section() {
  static const Section<GaugeSpec> section("in a gauge",
                                          {
                                              name_field("name", &GaugeSpec::name, Need::Required),
                                              choice_field("type", &GaugeSpec::type, gauge_types(), Need::Required),
                                              vector_field("position", &GaugeSpec::position, zeros, Need::Required),
                                              choice_field("axis", &GaugeSpec::axis, axes()),
                                              direction_field(),
                                          },
                                          check_gauge_axis);
  return section;
}

const Section<TransectSpec>& transect_section() {
  static const Section<TransectSpec> section(
      "in a transect",
      {
          name_field("name", &TransectSpec::name, Need::Required),
          vector_field("from", &TransectSpec::from, zeros, Need::Required),
          vector_field("to", &TransectSpec::to, zeros, Need::Required),
          integer_field("points", &TransectSpec::points, Range::closed(0, 10000)),
      },
      check_transect);
  return section;
}

const Section<GaugeNode>& gauge_node_section() {
  static const Section<GaugeNode> section(
      "in a gauge node",
      {
          part_field(&GaugeNode::gauge, choice_field("kind", &GaugeSpec::type, gauge_types(), Need::Required)),
          choice_field("coordinates", &GaugeNode::coordinates, gauge_coordinates()),
          gauge_node_position_field(),
          part_field(&GaugeNode::gauge, choice_field("axis", &GaugeSpec::axis, axes())),
          part_field(&GaugeNode::gauge, direction_field()),
      },
      check_gauge_node);
  return section;
}

const Section<Transform>& transform_section() {
  static const Section<Transform> section("in transform",
                                          {
                                              vector_field("translation", &Transform::translation, zeros),
                                              rotation_field(),
                                          });
  return section;
}

}  // namespace inundate::scenarios
