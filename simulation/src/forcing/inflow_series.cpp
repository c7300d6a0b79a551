#include "inundate/simulation/forcing/inflow_series.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "csv_cells.hpp"

namespace inundate::sim::forcing {
namespace {

using csv::parse_number;
using csv::split_cells;
using csv::trim;

double lerp_at(const std::vector<double>& t, const std::vector<double>& v, double x) {
  if (x <= t.front()) return v.front();
  if (x >= t.back()) return v.back();
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - t.begin()) - 1;
  const double w = (x - t[i]) / (t[i + 1] - t[i]);
  return v[i] + (v[i + 1] - v[i]) * w;
}

}  // namespace

InflowSeries constant_inflow(double level, double velocity, double tangential) {
  return InflowSeries{{0.0}, {level}, {velocity}, {tangential}};
}

InflowSample inflow_at(const InflowSeries& s, double t) {
  return {lerp_at(s.time, s.level, t), lerp_at(s.time, s.velocity, t), lerp_at(s.time, s.tangential, t)};
}

InflowSeries read_inflow_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the inflow file");
  InflowSeries s;
  std::string line;
  int number = 0, previous_line = 0;
  bool header_allowed = true;
  static const char* const kNames[] = {"time", "level", "velocity", "tangential_velocity"};
  while (std::getline(in, line)) {
    ++number;
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') continue;
    const std::vector<std::string> cells = split_cells(text);
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    double first = 0.0;
    const bool numeric = parse_number(cells[0], first);
    if (!numeric && header_allowed) {  // a header such as `time,level,velocity`
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (cells.size() != 3 && cells.size() != 4)
      throw std::runtime_error(where + "expected 3 or 4 columns (time s, level m, velocity m/s[, tangential_velocity "
                                       "m/s]), got " + std::to_string(cells.size()));
    double v[4] = {0, 0, 0, 0};
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (!parse_number(cells[c], v[c]))
        throw std::runtime_error(where + "the " + kNames[c] + " '" + trim(cells[c]) + "' is not a number");
    if (!s.time.empty() && !(v[0] > s.time.back()))
      throw std::runtime_error(where + "the time " + trim(cells[0]) + " s does not increase (line " +
                               std::to_string(previous_line) + " has an equal or later time)");
    s.time.push_back(v[0]);
    s.level.push_back(v[1]);
    s.velocity.push_back(v[2]);
    s.tangential.push_back(v[3]);
    previous_line = number;
  }
  if (s.time.empty()) throw std::runtime_error(file.string() + ": expected at least 1 row of time,level,velocity, found none");
  return s;
}

}  // namespace inundate::sim::forcing
