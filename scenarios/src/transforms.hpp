#pragma once
// Node transforms as the format defines them: p' = R p + t with R = Rz * Ry * Rx (angles in degrees),
// a child's transform applied first, then its parent's.
#include <vector>

#include "inundate/scenarios/scenario.hpp"

namespace inundate::scenarios {

Vec rotate(const Vec& point, const Vec& rotation_deg);
Vec apply_transform(const Transform& transform, const Vec& point);
// `chain` from the outermost ancestor to the node itself.
Vec apply_chain(const std::vector<const Transform*>& chain, const Vec& point);

}  // namespace inundate::scenarios
