#pragma once
// Scenario inflow/outflow nodes + the seeded particles → the open boundaries the run loop drives
// (simulation/forcing/open_boundary.hpp).
#include <functional>
#include <string>
#include <vector>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/scenarios/scenario.hpp"
#include "inundate/simulation/forcing/open_boundary.hpp"

namespace inundate::tools {

// One open face per inflow/outflow node, on a face of the scene's domain node. Default buffer width: the
// kernel support rounded up to whole Δx, plus Δx. Throws std::runtime_error naming the node when there is no
// domain node, the face carries one of the domain's walls, an inflow CSV is unreadable ("FILE:LINE: ...") or the
// face has no room for water. `info` gets one line per face.
sim::forcing::OpenBoundaries make_open_boundaries(const scenarios::Scenario& scenario, const geometry::SeedResult& seed,
                                                  const std::function<void(const std::string&)>& info = {});

// The inflow CSV files (absolute), for the scenario hash.
std::vector<std::string> open_boundary_files(const scenarios::Scenario& scenario);

}  // namespace inundate::tools
