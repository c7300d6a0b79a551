#include <yaml-cpp/yaml.h>

#include "inundate/scenarios/scenario_loader.hpp"
#include "settings_sections.hpp"

namespace inundate::scenarios {

std::string to_yaml(const Scenario& scenario) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  scenario_section().write(out, scenario, scenario.dimension);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace inundate::scenarios
