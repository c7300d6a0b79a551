#include "inundate/tools/scenario_hash.hpp"

#include <cstdio>

#include "inundate/scenarios/scenario_loader.hpp"

namespace inundate::tools {

std::uint64_t fnv1a_64(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string scenario_hash(const scenarios::Scenario& scenario) {
  scenarios::Scenario physics = scenario;
  physics.duration = 0.0;
  physics.outputs = scenarios::OutputSettings{};
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(fnv1a_64(scenarios::to_yaml(physics))));
  return text;
}

}  // namespace inundate::tools
