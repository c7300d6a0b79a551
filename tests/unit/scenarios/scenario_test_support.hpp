#pragma once
// Helpers shared by the scenario loader tests.
#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>

#include "inundate/scenarios/scenario_loader.hpp"

namespace inundate::scenarios::testing {

inline std::string scenario_data(const std::string& relative) {
  return std::string(INUNDATE_TEST_DATA) + "/scenarios/" + relative;
}

// The ScenarioError that `action` throws, or nullopt if it throws none.
inline std::optional<ScenarioError> error_from(const std::function<void()>& action) {
  try {
    action();
  } catch (const ScenarioError& error) {
    return error;
  }
  return std::nullopt;
}

inline std::optional<ScenarioError> parse_error(const std::string& text, const std::vector<Override>& overrides = {}) {
  return error_from([&] { parse_scenario(text, "test.yaml", overrides); });
}

// A valid 2D scenario with `extra` (whole lines) inserted before the scene, which starts on line 5 + the
// number of lines in `extra`.
inline std::string minimal_2d(const std::string& extra = "") {
  return "name: minimal\n"
         "dimension: 2\n"
         "dx: 0.01\n"
         "duration: 1\n" +
         extra +
         "scene:\n"
         "  - {type: water, name: pool, min: [0, 0], max: [1, 0.5]}\n";
}

// A 2D scenario header (4 lines) followed by `scene`, which starts on line 5.
inline std::string with_scene_2d(const std::string& scene) {
  return "name: nodes\n"
         "dimension: 2\n"
         "dx: 0.01\n"
         "duration: 1\n" +
         scene;
}

inline void expect_same_vec(const Vec& a, const Vec& b, const std::string& what) {
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a[i], b[i]) << what << "[" << i << "]";
}

// Equality of everything a scenario means; source lines (positions in a file) are left out.
inline void expect_same_node(const SceneNode& a, const SceneNode& b) {
  SCOPED_TRACE("node " + a.name);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.name, b.name);
  expect_same_vec(a.transform.translation, b.transform.translation, "translation");
  expect_same_vec(a.transform.rotation_deg, b.transform.rotation_deg, "rotation");
  switch (a.type) {
    case NodeType::Box:
      expect_same_vec(a.box.min, b.box.min, "box.min");
      expect_same_vec(a.box.max, b.box.max, "box.max");
      EXPECT_EQ(a.box.hollow, b.box.hollow);
      EXPECT_EQ(a.box.open_faces, b.box.open_faces);
      break;
    case NodeType::Polygon:
      EXPECT_EQ(a.polygon.vertices, b.polygon.vertices);
      break;
    case NodeType::Water:
      expect_same_vec(a.water.min, b.water.min, "water.min");
      expect_same_vec(a.water.max, b.water.max, "water.max");
      expect_same_vec(a.water.velocity, b.water.velocity, "water.velocity");
      break;
    case NodeType::Terrain: {
      const TerrainNode& t = a.terrain;
      const TerrainNode& u = b.terrain;
      EXPECT_EQ(t.source, u.source);
      EXPECT_EQ(t.file, u.file);
      EXPECT_EQ(t.source_crs, u.source_crs);
      EXPECT_EQ(t.band, u.band);
      EXPECT_EQ(t.sampling, u.sampling);
      EXPECT_EQ(t.fill_nodata, u.fill_nodata);
      EXPECT_EQ(t.vertical_offset, u.vertical_offset);
      EXPECT_EQ(t.elevation, u.elevation);
      EXPECT_EQ(t.at, u.at);
      EXPECT_EQ(t.gradient, u.gradient);
      EXPECT_EQ(t.bottom, u.bottom);
      break;
    }
    case NodeType::Buildings: {
      const BuildingsNode& c = a.buildings;
      const BuildingsNode& d = b.buildings;
      EXPECT_EQ(c.file, d.file);
      EXPECT_EQ(c.layer, d.layer);
      EXPECT_EQ(c.source_crs, d.source_crs);
      EXPECT_EQ(c.height_rule, d.height_rule);
      EXPECT_EQ(c.height_attribute, d.height_attribute);
      EXPECT_EQ(c.storey_height, d.storey_height);
      EXPECT_EQ(c.bad_height, d.bad_height);
      EXPECT_EQ(c.id_attribute, d.id_attribute);
      EXPECT_EQ(c.filter.attribute, d.filter.attribute);
      EXPECT_EQ(c.filter.values, d.filter.values);
      EXPECT_EQ(c.filter.bbox, d.filter.bbox);
      EXPECT_EQ(c.filter.min_area, d.filter.min_area);
      break;
    }
    case NodeType::Mesh:
      EXPECT_EQ(a.mesh.file, b.mesh.file);
      EXPECT_EQ(a.mesh.scale, b.mesh.scale);
      EXPECT_EQ(a.mesh.repair, b.mesh.repair);
      break;
    case NodeType::Sea:
    case NodeType::Bore:
      EXPECT_EQ(a.sea.level, b.sea.level);
      EXPECT_EQ(a.sea.region.min, b.sea.region.min);
      EXPECT_EQ(a.sea.region.max, b.sea.region.max);
      EXPECT_EQ(a.sea.region.polygon, b.sea.region.polygon);
      expect_same_vec(a.sea.velocity, b.sea.velocity, "sea.velocity");
      break;
    case NodeType::Domain:
      expect_same_vec(a.domain.min, b.domain.min, "domain.min");
      expect_same_vec(a.domain.max, b.domain.max, "domain.max");
      EXPECT_EQ(a.domain.walls, b.domain.walls);
      break;
    case NodeType::Debris: {
      const DebrisNode& c = a.debris;
      const DebrisNode& d = b.debris;
      EXPECT_EQ(c.shape, d.shape);
      expect_same_vec(c.min, d.min, "debris.min");
      expect_same_vec(c.max, d.max, "debris.max");
      EXPECT_EQ(c.file, d.file);
      EXPECT_EQ(c.density, d.density);
      EXPECT_EQ(c.mass, d.mass);
      expect_same_vec(c.velocity, d.velocity, "debris.velocity");
      expect_same_vec(c.angular_velocity, d.angular_velocity, "debris.angular_velocity");
      EXPECT_EQ(c.material, d.material);
      break;
    }
    case NodeType::Gauge:
      EXPECT_EQ(a.gauge.coordinates, b.gauge.coordinates);
      EXPECT_EQ(a.gauge.gauge.name, b.gauge.gauge.name);
      EXPECT_EQ(a.gauge.gauge.type, b.gauge.gauge.type);
      expect_same_vec(a.gauge.gauge.position, b.gauge.gauge.position, "gauge.position");
      EXPECT_EQ(a.gauge.gauge.axis, b.gauge.gauge.axis);
      EXPECT_EQ(a.gauge.gauge.direction, b.gauge.gauge.direction);
      break;
    case NodeType::Clip:
      EXPECT_EQ(a.clip.region.min, b.clip.region.min);
      EXPECT_EQ(a.clip.region.max, b.clip.region.max);
      EXPECT_EQ(a.clip.region.polygon, b.clip.region.polygon);
      break;
    case NodeType::WaveMaker: {
      const WaveMakerNode& c = a.wave_maker;
      const WaveMakerNode& d = b.wave_maker;
      EXPECT_EQ(c.motion, d.motion);
      expect_same_vec(c.position, d.position, "wave_maker.position");
      expect_same_vec(c.size, d.size, "wave_maker.size");
      EXPECT_EQ(c.axis, d.axis);
      EXPECT_EQ(c.sign, d.sign);
      EXPECT_EQ(c.start_time, d.start_time);
      EXPECT_EQ(c.height, d.height);
      EXPECT_EQ(c.depth, d.depth);
      EXPECT_EQ(c.crest_offset, d.crest_offset);
      EXPECT_EQ(c.file, d.file);
      EXPECT_EQ(c.interpolation, d.interpolation);
      break;
    }
    case NodeType::Inflow:
    case NodeType::Outflow: {
      const OpenBoundaryNode& c = a.open_boundary;
      const OpenBoundaryNode& d = b.open_boundary;
      EXPECT_EQ(c.face, d.face);
      EXPECT_EQ(c.level, d.level);
      EXPECT_EQ(c.velocity, d.velocity);
      EXPECT_EQ(c.tangential_velocity, d.tangential_velocity);
      EXPECT_EQ(c.file, d.file);
      EXPECT_EQ(c.width, d.width);
      break;
    }
    case NodeType::Group:
      break;
  }
  ASSERT_EQ(a.children.size(), b.children.size());
  for (std::size_t i = 0; i < a.children.size(); ++i) expect_same_node(a.children[i], b.children[i]);
}

inline void expect_same_scenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.source_file, b.source_file);
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.dx, b.dx);
  EXPECT_EQ(a.duration, b.duration);
  expect_same_vec(a.gravity, b.gravity, "gravity");
  EXPECT_EQ(a.crs, b.crs);
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(a.section.has_value(), b.section.has_value());
  if (a.section && b.section) {
    EXPECT_EQ(a.section->from, b.section->from);
    EXPECT_EQ(a.section->to, b.section->to);
  }
  EXPECT_EQ(a.particle_limit, b.particle_limit);
  EXPECT_EQ(a.fluid.density, b.fluid.density);
  EXPECT_EQ(a.fluid.kinematic_viscosity, b.fluid.kinematic_viscosity);
  const SolverSettings& s = a.solver;
  const SolverSettings& t = b.solver;
  EXPECT_EQ(s.kernel, t.kernel);
  EXPECT_EQ(s.h_over_dx, t.h_over_dx);
  EXPECT_EQ(s.cfl, t.cfl);
  EXPECT_EQ(s.alpha, t.alpha);
  EXPECT_EQ(s.free_surface_beta, t.free_surface_beta);
  EXPECT_EQ(s.ppe_tolerance, t.ppe_tolerance);
  EXPECT_EQ(s.ppe_max_iterations, t.ppe_max_iterations);
  EXPECT_EQ(s.shifting, t.shifting);
  EXPECT_EQ(s.shifting_coefficient, t.shifting_coefficient);
  EXPECT_EQ(s.shifting_scale, t.shifting_scale);
  EXPECT_EQ(s.smagorinsky, t.smagorinsky);
  EXPECT_EQ(s.smagorinsky_cs, t.smagorinsky_cs);
  EXPECT_EQ(s.free_surface_pressure, t.free_surface_pressure);
  EXPECT_EQ(s.wall_friction, t.wall_friction);
  EXPECT_EQ(s.wall_roughness, t.wall_roughness);
  EXPECT_EQ(s.kernel_gradient_correction, t.kernel_gradient_correction);
  EXPECT_EQ(s.collision_distance, t.collision_distance);
  EXPECT_EQ(s.dt_max, t.dt_max);
  EXPECT_EQ(s.dt_initial, t.dt_initial);
  EXPECT_EQ(s.reorder_interval, t.reorder_interval);
  EXPECT_EQ(a.outputs.snapshot_interval, b.outputs.snapshot_interval);
  EXPECT_EQ(a.outputs.checkpoint_interval, b.outputs.checkpoint_interval);
  EXPECT_EQ(a.outputs.gauge_interval, b.outputs.gauge_interval);
  ASSERT_EQ(a.outputs.gauges.size(), b.outputs.gauges.size());
  for (std::size_t i = 0; i < a.outputs.gauges.size(); ++i) {
    const GaugeSpec& g = a.outputs.gauges[i];
    const GaugeSpec& h = b.outputs.gauges[i];
    EXPECT_EQ(g.name, h.name);
    EXPECT_EQ(g.type, h.type);
    expect_same_vec(g.position, h.position, "gauge position");
    EXPECT_EQ(g.axis, h.axis);
    EXPECT_EQ(g.direction, h.direction);
  }
  ASSERT_EQ(a.scene.size(), b.scene.size());
  for (std::size_t i = 0; i < a.scene.size(); ++i) expect_same_node(a.scene[i], b.scene[i]);
}

}  // namespace inundate::scenarios::testing
