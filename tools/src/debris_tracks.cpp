#include "inundate/tools/debris_tracks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "inundate/tools/gauge_log.hpp"

namespace inundate::tools {

std::vector<DebrisTrack> read_debris_tracks(const std::filesystem::path& bodies_csv) {
  std::vector<DebrisTrack> tracks;
  if (!std::filesystem::exists(bodies_csv)) return tracks;
  const GaugeTable t = read_gauge_table(bodies_csv);
  // Columns after `time` (rows hold time first, so a name's index + 1 is its place in a row).
  auto column = [&](const char* name) {
    const auto it = std::find(t.names.begin(), t.names.end(), name);
    if (it == t.names.end())
      throw std::runtime_error(bodies_csv.string() + ": no column '" + name +
                               "' (expected time, body, x, y, z, ..., vx, vy, vz as inundate run writes them)");
    return static_cast<std::size_t>(it - t.names.begin()) + 1;
  };
  const std::size_t body = column("body"), x = column("x"), y = column("y"), z = column("z"), vx = column("vx"),
                    vy = column("vy"), vz = column("vz");
  std::map<int, DebrisTrack> by_body;
  for (const auto& row : t.rows) {
    const double b = row[body];
    if (!(b >= 0.0) || b != std::floor(b) || b > 1e9)
      throw std::runtime_error(bodies_csv.string() + ": the row at time " + std::to_string(row[0]) +
                               " names body " + std::to_string(b) + " (expected an index 0, 1, ...)");
    DebrisTrack& track = by_body[static_cast<int>(b)];
    track.body = static_cast<int>(b);
    track.points.push_back({row[0], row[x], row[y], row[z]});
    track.speed_max = std::max(track.speed_max, std::sqrt(row[vx] * row[vx] + row[vy] * row[vy] + row[vz] * row[vz]));
  }
  for (auto& [id, track] : by_body) {
    std::stable_sort(track.points.begin(), track.points.end(), [](const auto& a, const auto& c) { return a[0] < c[0]; });
    for (std::size_t k = 1; k < track.points.size(); ++k)
      track.distance += std::hypot(track.points[k][1] - track.points[k - 1][1], track.points[k][2] - track.points[k - 1][2]);
    const auto& a = track.points.front();
    const auto& e = track.points.back();
    track.displacement = std::hypot(e[1] - a[1], e[2] - a[2]);
    tracks.push_back(std::move(track));
  }
  return tracks;
}

}  // namespace inundate::tools
