#pragma once
// Still water 0.15 m deep in a 2 m tank over a 1:10 slope that meets the still surface at x = 1.5 m, 2D,
// Δx = 0.01 m: the scene of StillWaterOverASlope and of bench/shoreline_film_probe.cpp.
#include "inundate/scenarios/scenario.hpp"

namespace inundate::testing {

inline constexpr double kStillSlopeDx = 0.01, kStillSlopeDepth = 0.15, kStillSlopeLength = 2.0, kStillSlope = 0.1;

inline scenarios::Scenario still_slope_scene(double duration) {
  const double L = kStillSlopeLength;
  scenarios::Scenario s;
  s.name = "still_slope";
  s.dimension = 2;
  s.dx = kStillSlopeDx;
  s.duration = duration;
  s.gravity = {0, -9.81, 0};
  scenarios::SceneNode tank;
  tank.type = scenarios::NodeType::Box;
  tank.box.min = {0, 0, 0};
  tank.box.max = {L, 0.4, 0};
  tank.box.hollow = true;
  tank.box.open_faces = {"ymax"};
  scenarios::SceneNode beach;
  beach.type = scenarios::NodeType::Polygon;
  beach.polygon.vertices = {{0.0, 0.0}, {L, kStillSlope * L}, {L, -0.05}, {0.0, -0.05}};
  scenarios::SceneNode water;
  water.type = scenarios::NodeType::Water;
  water.water.min = {0, 0, 0};
  water.water.max = {L, kStillSlopeDepth, 0};
  s.scene = {tank, beach, water};
  return s;
}

}  // namespace inundate::testing
