#pragma once
// The water level and velocity prescribed at an inflow boundary as functions of time: samples, interpolated
// linearly, held constant before the first and after the last sample (one sample: constant).
#include <filesystem>
#include <vector>

namespace inundate::sim::forcing {

struct InflowSeries {
  std::vector<double> time;        // s, strictly increasing, at least 1 sample
  std::vector<double> level;       // m, local vertical coordinate of the water surface
  std::vector<double> velocity;    // m/s into the domain, normal to the face
  std::vector<double> tangential;  // m/s along the face (3D), 0 in 2D
};

struct InflowSample {
  double level = 0.0, velocity = 0.0, tangential = 0.0;
};

// Constant level and velocities.
InflowSeries constant_inflow(double level, double velocity, double tangential = 0.0);

InflowSample inflow_at(const InflowSeries& s, double t);

// Reads rows `time,level,velocity[,tangential_velocity]` (s, m, m/s, m/s): '#' comment lines and blank lines are
// skipped, a first line that is not numeric is a header. Throws std::runtime_error "FILE:LINE: message" for
// unreadable numbers, a wrong column count, times that do not increase, or no rows.
InflowSeries read_inflow_csv(const std::filesystem::path& file);

}  // namespace inundate::sim::forcing
