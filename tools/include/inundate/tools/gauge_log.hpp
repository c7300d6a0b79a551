#pragma once
// gauges.csv: one header line `time,<gauge name>,...`, then one row per sample: the simulated time and
// one value per gauge, each written with %.17g (so that it reads back bit for bit; `nan` where a gauge
// had nothing to measure). Names with a comma, a quote or a line break are quoted as in RFC 4180.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace inundate::tools {

struct GaugeTable {
  std::vector<std::string> names;          // without "time"
  std::vector<std::vector<double>> rows;   // time, then one value per gauge
};

// Reads gauges.csv. Rows that do not parse (a line cut short by a crash) are skipped.
// Throws std::runtime_error naming the file when it cannot be read or has no valid header.
GaugeTable read_gauge_table(const std::filesystem::path& path);

std::string gauge_header_line(const std::vector<std::string>& names);  // without the line break
std::string gauge_row_line(double time, const std::vector<double>& values);

// The open gauges.csv of a run. Errors throw std::runtime_error naming the file.
class GaugeLog {
 public:
  GaugeLog() = default;

  // A fresh file (an existing one is replaced) holding the header only.
  static GaugeLog create(const std::filesystem::path& path, const std::vector<std::string>& names);

  // Resuming at simulated time `time`: keeps the header and the rows with time <= `time` byte for byte and
  // drops the rest. Refuses a file whose gauges differ from `names`. A missing file is created afresh;
  // `created` tells. `dropped` gets the number of rows removed.
  static GaugeLog resume(const std::filesystem::path& path, const std::vector<std::string>& names, double time,
                         bool& created, std::size_t& dropped);

  void append(double time, const std::vector<double>& values);
  void flush();
  const std::filesystem::path& path() const { return path_; }

 private:
  void open_for_append();
  void check(const char* what);

  std::filesystem::path path_;
  std::ofstream out_;
};

}  // namespace inundate::tools
