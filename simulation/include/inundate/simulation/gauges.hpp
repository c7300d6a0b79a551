#pragma once
// Gauges sampled from the particles during a run: front position, water level, point pressure.
#include <string>

#include <vector>

#include "inundate/simulation/kernels.hpp"
#include "inundate/simulation/neighbours.hpp"
#include "inundate/simulation/particles.hpp"

namespace inundate::sim {

enum class GaugeKind { Front, WaterLevel, Pressure, Depth, Velocity };

struct GaugeDefinition {
  std::string name;
  GaugeKind kind = GaugeKind::Pressure;
  Vec3 position;           // pressure: the point; water_level: the horizontal location; front: the origin
  int axis = 0;            // front only
  double direction = 1.0;  // front only: +1 leading edge towards +axis, −1 towards −axis
  double bed = 0.0;        // depth only: the ground elevation under the gauge
};

class GaugeSampler {
 public:
  GaugeSampler(std::vector<GaugeDefinition> gauges, const Kernel& kernel, double dx);

  const std::vector<GaugeDefinition>& gauges() const { return gauges_; }

  // The columns of sample(): one per gauge, named after it, except velocity gauges: `<name>.u`, `<name>.v`
  // (and `<name>.w` in 3D).
  std::vector<std::string> column_names(int dimension) const;

  // One value per column (NaN where it has nothing to measure, e.g. no water at a water-level gauge).
  //  front: max over the "connected" fluid particles of the largest body of water of direction·(x_i − origin)[axis],
  //    plus Δx/2; a particle is connected when it has at least two fluid neighbours, which ignores isolated splash
  //    particles, and the body is the largest set of fluid particles linked by pairs closer than the kernel's
  //    support, which ignores a few particles that detached together (spray, a droplet sliding up a beach);
  //  water_level: highest connected fluid particle within h (horizontally) of the gauge, plus Δx/2;
  //  pressure: Shepard average Σ p_j W_j / Σ W_j over fluid and wall particles around the point;
  //  depth: the water level as above minus `bed`; 0 where the column is dry;
  //  velocity: Shepard average Σ u_j W_j / Σ W_j over the fluid particles around the point.
  // `list` is the neighbour list of the current positions or of the previous step's.
  std::vector<double> sample(const Particles& p, const NeighbourList& list) const;

 private:
  std::vector<GaugeDefinition> gauges_;
  Kernel kernel_;
  double dx_;
};

}  // namespace inundate::sim
