#pragma once
// YAML scenario files -> Scenario structs, with messages that name file:line:column and the key.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "inundate/scenarios/scenario.hpp"

namespace inundate::scenarios {

// Every problem with a scenario file or an override. what() is the full message, e.g.
//   "dam.yaml:12:5: solver.cfl: 1.5 is out of range; allowed: 0 < cfl <= 1"
// A problem with an override has line 0 and reads "--set solver.cfl: ..." (key() is the override's path);
// one with the file as a whole (it cannot be read) has line 0, no key, and reads "dam.yaml: ...".
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, int column, std::string key, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }      // 1-based; 0 when not tied to a line (e.g. an override)
  int column() const { return column_; }  // 1-based
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
};

// `--set path=value`: a dotted path to any scalar of the scenario, e.g. "solver.cfl=0.1",
// "dx=0.01", "scene.tank.box.max.1=0.8" (sequence elements by index, scene nodes by name or index).
// Children are selected right below their parent ("scene.site.tank.max.1"), and the type name before a
// node's own keys may be left out ("scene.tank.max.1"). The full scheme is in scenarios/FORMAT.md.
struct Override {
  std::string path;
  std::string value;
};
// Splits "path=value"; throws ScenarioError (line 0) if there is no '='.
Override parse_override(const std::string& text);

// Loads, applies overrides, fills defaults, validates. Throws ScenarioError.
Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides = {});
// Same from text; `file_name` is used in messages only.
Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name,
                        const std::vector<Override>& overrides = {});

// The resolved scenario (all defaults filled in, overrides applied) as YAML that load_scenario accepts.
std::string to_yaml(const Scenario& scenario);

}  // namespace inundate::scenarios
