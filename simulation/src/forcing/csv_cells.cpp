#include "csv_cells.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace inundate::sim::forcing::csv {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

bool parse_number(const std::string& cell, double& value) {
  const std::string text = trim(cell);
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno == 0 && std::isfinite(value);
}

std::vector<std::string> split_cells(const std::string& text) {
  std::vector<std::string> cells;
  std::stringstream ss(text);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  if (!text.empty() && text.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace inundate::sim::forcing::csv
