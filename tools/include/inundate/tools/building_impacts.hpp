#pragma once
// Debris impacts on buildings (impacts.csv): the contact impulses of the rigid bodies against the static solids,
// given to the building whose walls or roof the contact point lies on, as the force on the building over each step.
#include <string>
#include <vector>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/simulation/bodies/body_system.hpp"

namespace inundate::tools {

// Columns of impacts.csv after `time` (the end of the step): one row per building and body in contact in that step.
//   building: the building's index (0-based, the order of exposure.csv's rows and of the case's buildings);
//   body: the body's index (bodies.csv); fx, fy, fz: the mean force of the body on the building over the step (N),
//   the body's contact impulse from the building, reversed, over Δt; impulse: its magnitude |J| (N s).
const std::vector<std::string>& impact_columns();

// Which building a contact (point in local coordinates, normal from the solid into the body) lies on: the nearest
// footprint within `tolerance` horizontally (0 when inside), with the point between the ground − tolerance and the
// roof + tolerance, except a contact facing up (n_z > 0.7) below the ground + tolerance: that is the ground at the
// building's foot (a car parked beside it). 3D only.
class BuildingLocator {
 public:
  BuildingLocator(const std::vector<geometry::BuildingRecord>& buildings, double tolerance);
  int building_at(const sim::Vec3& point, const sim::Vec3& normal) const;  // −1: none
  bool empty() const { return buildings_ == nullptr || buildings_->empty(); }

 private:
  const std::vector<geometry::BuildingRecord>* buildings_ = nullptr;
  double tolerance_ = 0.0;
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> bounds_;  // each footprint's box grown by the tolerance
};

struct BuildingImpact {
  int building = -1, body = -1;
  sim::Vec3 force;     // on the building, N (mean over the step)
  double impulse = 0;  // |J|, N s
};

// The impacts of the last body step (`bodies.contacts()` with their impulses) on buildings, summed per building and
// body, in order of building then body.
std::vector<BuildingImpact> building_impacts(const sim::BodySystem& bodies, const BuildingLocator& locator, double dt);

}  // namespace inundate::tools
