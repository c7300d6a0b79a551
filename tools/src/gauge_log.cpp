#include "inundate/tools/gauge_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace inundate::tools {
namespace {

std::string quote_if_needed(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Splits one CSV line (RFC 4180 quoting); nullopt for an unterminated quote.
std::optional<std::vector<std::string>> split_csv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (quoted) return std::nullopt;
  return fields;
}

std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

// A data row with exactly `columns` numbers, or nullopt.
std::optional<std::vector<double>> parse_row(const std::string& line, std::size_t columns) {
  const auto fields = split_csv(line);
  if (!fields || fields->size() != columns) return std::nullopt;
  std::vector<double> row;
  row.reserve(columns);
  for (const auto& f : *fields) {
    const auto v = parse_number(f);
    if (!v) return std::nullopt;
    row.push_back(*v);
  }
  return row;
}

void append_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
  } else if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
  } else {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    out += text;
  }
}

struct RawFile {
  std::string header;
  std::vector<std::string> names;
  std::vector<std::string> lines;  // data lines, without line breaks
};

RawFile read_raw(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the gauge file: " + std::strerror(errno));
  RawFile raw;
  if (!std::getline(in, raw.header))
    throw std::runtime_error(path.string() + ": the gauge file is empty (expected the header 'time,...')");
  const auto header = split_csv(raw.header);
  if (!header || header->empty() || (*header)[0] != "time")
    throw std::runtime_error(path.string() + ": not a gauge file: the first line does not start with 'time'");
  raw.names.assign(header->begin() + 1, header->end());
  for (std::string line; std::getline(in, line);) raw.lines.push_back(line);
  if (in.bad()) throw std::runtime_error(path.string() + ": reading the gauge file failed");
  return raw;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ", ";
    out += names[i];
  }
  return names.empty() ? "no gauges" : out;
}

}  // namespace

std::string gauge_header_line(const std::vector<std::string>& names) {
  std::string line = "time";
  for (const auto& n : names) {
    line += ',';
    line += quote_if_needed(n);
  }
  return line;
}

std::string gauge_row_line(double time, const std::vector<double>& values) {
  std::string line;
  append_number(line, time);
  for (double v : values) {
    line += ',';
    append_number(line, v);
  }
  return line;
}

GaugeTable read_gauge_table(const std::filesystem::path& path) {
  const RawFile raw = read_raw(path);
  GaugeTable table;
  table.names = raw.names;
  for (const auto& line : raw.lines)
    if (auto row = parse_row(line, raw.names.size() + 1)) table.rows.push_back(std::move(*row));
  return table;
}

GaugeLog GaugeLog::create(const std::filesystem::path& path, const std::vector<std::string>& names) {
  GaugeLog log;
  log.path_ = path;
  log.out_.open(path, std::ios::binary | std::ios::trunc);
  log.check("creating");
  log.out_ << gauge_header_line(names) << '\n';
  log.check("writing");
  return log;
}

GaugeLog GaugeLog::resume(const std::filesystem::path& path, const std::vector<std::string>& names, double time,
                          bool& created, std::size_t& dropped) {
  created = false;
  dropped = 0;
  if (!std::filesystem::exists(path)) {
    created = true;
    return create(path, names);
  }
  const RawFile raw = read_raw(path);
  if (raw.names != names)
    throw std::runtime_error(path.string() + " records the gauges " + join_names(raw.names) +
                             " but the scenario has " + join_names(names) +
                             "; resume with the same gauges (or start afresh without --resume)");
  std::string kept = raw.header + "\n";
  for (const auto& line : raw.lines) {
    const auto row = parse_row(line, names.size() + 1);
    if (row && (*row)[0] <= time)
      kept += line + "\n";
    else
      ++dropped;
  }
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << kept;
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": writing the gauge file failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": replacing the gauge file failed: " + ec.message());
  }
  GaugeLog log;
  log.path_ = path;
  log.open_for_append();
  return log;
}

void GaugeLog::open_for_append() {
  out_.open(path_, std::ios::binary | std::ios::app);
  check("opening");
}

void GaugeLog::append(double time, const std::vector<double>& values) {
  out_ << gauge_row_line(time, values) << '\n';
  check("writing");
}

void GaugeLog::flush() {
  if (!out_.is_open()) return;
  out_.flush();
  check("writing");
}

void GaugeLog::check(const char* what) {
  if (!out_) throw std::runtime_error(path_.string() + ": " + what + " the gauge file failed");
}

}  // namespace inundate::tools
