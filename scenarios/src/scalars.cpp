#include "scalars.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace inundate::scenarios {

namespace {

std::string_view without_plus_sign(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  return text;
}

std::optional<double> parse_double(std::string_view text) {
  text = without_plus_sign(text);
  double parsed = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(parsed)) return std::nullopt;
  return parsed;
}

std::optional<int> parse_int(std::string_view text) {
  text = without_plus_sign(text);
  int parsed = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return parsed;
}

void require_scalar(const Value& value, std::string_view expected) {
  if (!value.is_scalar()) value.fail("expected " + std::string(expected) + ", got " + value.describe());
}

void check_range(const Value& value, double number, const Range& range, std::string_view name) {
  if (range.contains(number)) return;
  value.fail(value.scalar() + " is out of range; allowed: " + range.describe(name));
}

bool all_digits(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool has_path_separator(std::string_view name) {
  return name.find('.') != std::string_view::npos || name.find('=') != std::string_view::npos;
}

}  // namespace

bool Range::contains(double value) const {
  if (low && (low_open ? value <= *low : value < *low)) return false;
  if (high && (high_open ? value >= *high : value > *high)) return false;
  return true;
}

std::string Range::describe(std::string_view name) const {
  std::string text;
  if (low && high) {
    text = format_number(*low) + (low_open ? " < " : " <= ") + std::string(name) + (high_open ? " < " : " <= ") +
           format_number(*high);
  } else if (low) {
    text = std::string(name) + (low_open ? " > " : " >= ") + format_number(*low);
  } else if (high) {
    text = std::string(name) + (high_open ? " < " : " <= ") + format_number(*high);
  } else {
    text = "any " + std::string(name);
  }
  return text;
}

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return error == std::errc{} ? std::string(buffer.data(), end) : std::to_string(value);
}

double read_number(const Value& value) {
  require_scalar(value, "a number");
  const auto number = parse_double(value.scalar());
  if (!number) value.fail("expected a number, got '" + value.scalar() + "'");
  return *number;
}

double read_number(const Value& value, const Range& range, std::string_view name) {
  const double number = read_number(value);
  check_range(value, number, range, name);
  return number;
}

int read_integer(const Value& value, const Range& range, std::string_view name) {
  require_scalar(value, "an integer");
  const auto number = parse_int(value.scalar());
  if (!number) value.fail("expected an integer, got '" + value.scalar() + "'");
  check_range(value, *number, range, name);
  return *number;
}

bool read_bool(const Value& value) {
  require_scalar(value, "true or false");
  if (value.scalar() == "true") return true;
  if (value.scalar() == "false") return false;
  value.fail("expected true or false, got '" + value.scalar() + "'");
}

std::string read_string(const Value& value) {
  require_scalar(value, "a string");
  return value.scalar();
}

Vec read_vector(const Value& value, std::size_t count, std::string_view note) {
  std::string expected = "a list of " + std::to_string(count) + " numbers";
  if (!note.empty()) expected += " (" + std::string(note) + ")";
  if (!value.is_list() || value.size() != count) value.fail("expected " + expected + ", got " + value.describe());
  Vec vector{0, 0, 0};
  for (std::size_t i = 0; i < count; ++i) vector[i] = read_number(value.element(i));
  return vector;
}

std::string read_path_name(const Value& value) {
  const std::string name = read_string(value);
  if (name.empty()) value.fail("the name is empty; expected a non-empty name, or no name key");
  if (has_path_separator(name)) {
    value.fail("the name '" + name + "' contains '.' or '='; expected a name without them (they separate the "
               "parts of --set paths)");
  }
  if (all_digits(name)) {
    value.fail("the name '" + name + "' is a number; expected a name with a letter in it (numbers select by "
               "index in --set paths)");
  }
  return name;
}

bool is_path_name(std::string_view name) { return !name.empty() && !has_path_separator(name) && !all_digits(name); }

}  // namespace inundate::scenarios
