#pragma once
// The JSON attributes of case.h5 (buildings, gauges, inputs) to and from the seeder's structs.
#include <string>
#include <vector>

#include "inundate/geometry/seed_particles.hpp"

namespace inundate::tools {

std::string buildings_to_json(const std::vector<geometry::BuildingRecord>& buildings);
std::vector<geometry::BuildingRecord> buildings_from_json(const std::string& text);
std::string gauges_to_json(const std::vector<scenarios::GaugeSpec>& gauges);
std::vector<scenarios::GaugeSpec> gauges_from_json(const std::string& text);
std::string strings_to_json(const std::vector<std::string>& strings);
std::vector<std::string> strings_from_json(const std::string& text);

}  // namespace inundate::tools
