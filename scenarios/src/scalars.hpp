#pragma once
// Typed reads of single values and of fixed-length number lists, with range checks.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "inundate/scenarios/scenario.hpp"
#include "source.hpp"

namespace inundate::scenarios {

// An interval of allowed values; either end may be open, closed or absent.
struct Range {
  std::optional<double> low;
  std::optional<double> high;
  bool low_open = false;
  bool high_open = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::nullopt, true, false}; }
  static Range non_negative() { return {0.0, std::nullopt, false, false}; }
  static Range at_least(double low) { return {low, std::nullopt, false, false}; }
  static Range closed(double low, double high) { return {low, high, false, false}; }
  static Range open(double low, double high) { return {low, high, true, true}; }
  static Range open_closed(double low, double high) { return {low, high, true, false}; }

  bool contains(double value) const;
  bool is_any() const { return !low && !high; }
  // "0 < cfl <= 1", "dx > 0", "1 <= h_over_dx <= 2".
  std::string describe(std::string_view name) const;
};

std::string format_number(double value);  // shortest text that reads back to the same double

double read_number(const Value& value);
double read_number(const Value& value, const Range& range, std::string_view name);
int read_integer(const Value& value, const Range& range, std::string_view name);
bool read_bool(const Value& value);
std::string read_string(const Value& value);
// A list of exactly `count` numbers into the first components of a Vec (the rest 0); `note` explains
// the count in the message, e.g. "one per dimension".
Vec read_vector(const Value& value, std::size_t count, std::string_view note = {});

// Fails unless `value` is a usable name for a node or gauge: --set paths select by name, so a name
// may not contain '.', nor be all digits (digits select by index).
std::string read_path_name(const Value& value);
bool is_path_name(std::string_view name);

}  // namespace inundate::scenarios
