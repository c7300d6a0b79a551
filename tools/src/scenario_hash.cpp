#include "inundate/tools/scenario_hash.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/tools/open_boundaries.hpp"
#include "inundate/tools/wave_makers.hpp"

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
  std::string bytes = scenarios::to_yaml(physics);
  // The bytes of the files that drive the motion (wave maker and inflow CSVs) are physics too.
  std::vector<std::string> files = wave_maker_files(scenario);
  for (const std::string& file : open_boundary_files(scenario)) files.push_back(file);
  for (const std::string& file : files) {
    bytes += "\nfile " + file + "\n";
    std::ifstream in(file, std::ios::binary);
    if (in) bytes.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(fnv1a_64(bytes)));
  return text;
}

}  // namespace inundate::tools
