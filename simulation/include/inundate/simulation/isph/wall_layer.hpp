#pragma once
// A fluid particle's wall layer (config.thin_layers), computed once per step by kernel_sums (isph/steps.hpp) and
// kept in the solver's work arrays for the thin-layer pressures and the corrector.
#include "inundate/simulation/particles.hpp"

namespace inundate::sim::isph {

// The wall a fluid particle touches, for config.thin_layers: the kernel-weighted mean of its Kind::Wall
// neighbours' normals (unit; zero when it has none) and the thickness along it of the water column it is in: from
// the wall's face (Δx/2 beyond the nearest wall particle's centre) to the top of the highest fluid particle in the
// column over it, itself included (a film of k rows on a flat wall: kΔx).
struct WallLayer {
  Vec3 normal{};
  double thickness = 0.0;
  Vec3 to_top{};  // from particle i to the highest fluid particle (along the normal) in the column over it
};

}  // namespace inundate::sim::isph
