#pragma once
// The `inflow` and `outflow` node types: open boundaries on a vertical face of the domain.
#include "node_types.hpp"

namespace inundate::scenarios {

NodeTypeEntry inflow_entry();
NodeTypeEntry outflow_entry();

}  // namespace inundate::scenarios
