#pragma once
// A YAML map checked against the keys it may have: unknown keys (with "did you mean"), repeated keys
// and missing required keys all fail with the key's own position.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "source.hpp"

namespace inundate::scenarios {

class MapView {
 public:
  // Fails unless `value` is a map (null counts as empty) whose keys are all in `allowed`, each once.
  // `title` places the map in messages: "at the top level", "in solver", "in box node scene.tank".
  MapView(const Value& value, const std::vector<std::string>& allowed, std::string title);

  const Value& value() const { return value_; }
  const std::string& title() const { return title_; }

  std::optional<Value> find(std::string_view key) const;
  // `expected` describes the missing value: "a number with dx > 0".
  Value require(std::string_view key, std::string_view expected) const;

 private:
  struct Entry {
    std::string key;
    Value value;
  };

  void add_entry(const YAML::Node& key, const YAML::Node& value, const std::vector<std::string>& allowed);

  Value value_;
  std::string title_;
  std::vector<Entry> entries_;
};

// The value of `key` in a YAML map, or an undefined node; the first one if the key is repeated.
YAML::Node lookup(const YAML::Node& map, std::string_view key);

}  // namespace inundate::scenarios
