#include "map_view.hpp"

#include <algorithm>

#include "suggestions.hpp"

namespace inundate::scenarios {

MapView::MapView(const Value& value, const std::vector<std::string>& allowed, std::string title)
    : value_(value), title_(std::move(title)) {
  if (value.is_null()) return;
  if (!value.is_map()) value.fail("expected a map (keys: " + join(allowed) + "), got " + value.describe());
  for (auto it = value.node().begin(); it != value.node().end(); ++it) add_entry(it->first, it->second, allowed);
}

void MapView::add_entry(const YAML::Node& key, const YAML::Node& value, const std::vector<std::string>& allowed) {
  const Value key_value(key, value_.path(), value_.where(), value_.context());
  if (!key.IsScalar()) key_value.fail("expected a key name, got " + key_value.describe());
  const std::string& name = key.Scalar();
  const std::string path = value_.child_path(name);
  const Location& key_where = key_value.where();
  const ReadContext& context = value_.context();
  if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
    context.source.fail(
        key_where, path,
        "unknown key '" + name + "' " + title_ + "; " + did_you_mean_or_list(name, allowed, "allowed keys"));
  }
  if (const auto first = find(name)) {
    context.source.fail(key_where, path,
                        "the key '" + name + "' appears twice " + title_ + " (first on line " +
                            std::to_string(first->line()) + "); expected each key once");
  }
  entries_.push_back(Entry{name, Value(value, path, key_where, context)});
}

std::optional<Value> MapView::find(std::string_view key) const {
  for (const Entry& entry : entries_) {
    if (entry.key == key) return entry.value;
  }
  return std::nullopt;
}

Value MapView::require(std::string_view key, std::string_view expected) const {
  if (auto found = find(key)) return *found;
  value_.context().source.fail(value_.where(), value_.child_path(key),
                               "missing required key '" + std::string(key) + "' " + title_ + "; expected " +
                                   std::string(key) + ": " + std::string(expected));
}

YAML::Node lookup(const YAML::Node& map, std::string_view key) {
  if (map.IsMap()) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

}  // namespace inundate::scenarios
