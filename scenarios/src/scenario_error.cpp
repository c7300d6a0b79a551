#include <utility>

#include "inundate/scenarios/scenario_loader.hpp"

namespace inundate::scenarios {

namespace {

// "FILE:LINE:COL: KEY: message" for a position in a file; "--set KEY: message" for an override
// (line 0 with a key); "FILE: message" for the file as a whole (line 0, no key).
std::string format_message(const std::string& file, int line, int column, const std::string& key,
                           const std::string& message) {
  if (line <= 0) {
    if (!key.empty()) return "--set " + key + ": " + message;
    return file.empty() ? message : file + ": " + message;
  }
  std::string text = file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  if (!key.empty()) text += key + ": ";
  return text + message;
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key, const std::string& message)
    : std::runtime_error(format_message(file, line, column, key, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)) {}

Override parse_override(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) {
    throw ScenarioError("", 0, 0, text, "no '=' in the override; expected PATH=VALUE, e.g. solver.cfl=0.1");
  }
  Override result{text.substr(0, equals), text.substr(equals + 1)};
  if (result.path.empty()) {
    throw ScenarioError("", 0, 0, text, "the path before '=' is empty; expected PATH=VALUE, e.g. dx=0.01");
  }
  return result;
}

}  // namespace inundate::scenarios
