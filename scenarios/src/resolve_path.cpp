#include <filesystem>

#include "inundate/scenarios/scenario.hpp"

namespace inundate::scenarios {

std::string resolve_path(const Scenario& scenario, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path given(path);
  if (given.empty() || given.is_absolute()) return path;
  // A scenario named without a folder ("city.yaml", run from its own folder) has an empty parent: the current one.
  const fs::path folder = fs::path(scenario.source_file).parent_path();
  return ((folder.empty() ? fs::current_path() : fs::absolute(folder)) / given).lexically_normal().string();
}

}  // namespace inundate::scenarios
