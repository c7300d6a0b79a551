#include "overrides.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <string>

#include "map_view.hpp"
#include "node_types.hpp"
#include "scalars.hpp"
#include "scene_reader.hpp"
#include "settings_sections.hpp"
#include "suggestions.hpp"

namespace inundate::scenarios {

namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> segments;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    segments.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return segments;
    start = dot + 1;
  }
}

std::optional<std::size_t> parse_index(const std::string& text) {
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  std::size_t index = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), index);
  if (error != std::errc{}) return std::nullopt;
  return index;
}

std::vector<std::string> element_names(const YAML::Node& list) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node name = lookup(list[i], "name");
    if (name.IsScalar()) names.push_back(name.Scalar());
  }
  return names;
}

// One override walking down the tree and the schema together, segment by segment.
class OverrideWalk {
 public:
  OverrideWalk(const Override& override_value, Source& source)
      : override_(override_value), segments_(split_path(override_value.path)), source_(source) {}

  void apply(YAML::Node& root) {
    if (std::any_of(segments_.begin(), segments_.end(), [](const std::string& s) { return s.empty(); })) {
      fail("the path has an empty part; expected keys separated by single dots, e.g. solver.cfl");
    }
    root_ = root;
    walk_map(root, scenario_section().schema(), 0);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw ScenarioError(source_.file_name(), 0, 0, override_.path, message);
  }

  std::string prefix(std::size_t end) const {
    std::string text;
    for (std::size_t i = 0; i < end && i < segments_.size(); ++i) text += (i > 0 ? "." : "") + segments_[i];
    return text;
  }

  bool is_last(std::size_t i) const { return i + 1 == segments_.size(); }

  [[noreturn]] void fail_not_a_value(std::size_t i, const std::string& what, const std::string& example) const {
    fail("'" + prefix(i + 1) + "' is " + what + ", not a single value; expected a path to one value in it, e.g. " +
         prefix(i + 1) + "." + example);
  }

  [[noreturn]] void fail_below_value(std::size_t i) const {
    fail("'" + prefix(i + 1) + "' is a single value; expected the path to end there");
  }

  YAML::Node make_value() {
    YAML::Node value(override_.value);
    source_.record_override(value, override_.path);
    return value;
  }

  YAML::Node make_container(YAML::NodeType::value type) {
    YAML::Node container(type);
    source_.record_override(container, override_.path);
    return container;
  }

  int dimension_for_defaults(std::size_t i) const {
    const YAML::Node dimension = lookup(root_, "dimension");
    if (dimension.IsScalar() && (dimension.Scalar() == "2" || dimension.Scalar() == "3")) {
      return dimension.Scalar() == "2" ? 2 : 3;
    }
    fail("cannot create '" + prefix(i + 1) + "' from its defaults without a valid dimension (2 or 3) in the file");
  }

  std::string map_title(std::size_t i) const { return i == 0 ? "at the top level" : "in " + prefix(i); }

  void walk_map(YAML::Node map, const MapSchema& schema, std::size_t i) {
    const std::string& segment = segments_[i];
    const KeyShape* key = schema.find(segment);
    if (key == nullptr) {
      fail("unknown key '" + segment + "' " + map_title(i) + "; " +
           did_you_mean_or_list(segment, schema.names(), "allowed keys"));
    }
    walk_key(map, *key, i);
  }

  // segments_[i] is `key`, a key of `map`.
  void walk_key(YAML::Node map, const KeyShape& key, std::size_t i) {
    switch (key.shape) {
      case Shape::Scalar:
        if (!is_last(i)) fail_below_value(i);
        map[key.name] = make_value();
        return;
      case Shape::ScalarOrVector:
        if (is_last(i)) {
          map[key.name] = make_value();
          return;
        }
        walk_vector(map, key, i);
        return;
      case Shape::Vector:
        if (is_last(i)) fail_not_a_value(i, "a list of numbers", "0");
        walk_vector(map, key, i);
        return;
      case Shape::Map:
        if (is_last(i)) fail_not_a_value(i, "a map", key.nested->keys.front().name);
        walk_map(existing_or_new_map(map, key, i), *key.nested, i + 1);
        return;
      case Shape::List:
        if (is_last(i)) fail_not_a_value(i, "a list", "0");
        walk_list(existing_list(map, key, i), i + 1);
        return;
      case Shape::NamedList:
        if (is_last(i)) fail_not_a_value(i, "a list", "0." + key.nested->keys.front().name);
        walk_map(select(existing_list(map, key, i), i + 1, "entry"), *key.nested, i + 2);
        return;
      case Shape::NodeList:
        if (is_last(i)) fail_not_a_value(i, "a list of nodes", "0.type");
        walk_node(select(existing_list(map, key, i), i + 1, "node"), i + 2);
        return;
    }
  }

  YAML::Node existing_or_new_map(YAML::Node map, const KeyShape& key, std::size_t i) {
    YAML::Node existing = lookup(map, key.name);
    if (existing.IsMap()) return existing;
    if (existing.IsDefined() && !existing.IsNull()) {
      fail("'" + prefix(i + 1) + "' in the file is not a map; expected the file to have a map there");
    }
    YAML::Node created = make_container(YAML::NodeType::Map);
    map[key.name] = created;
    return created;
  }

  YAML::Node existing_list(const YAML::Node& map, const KeyShape& key, std::size_t i) const {
    YAML::Node existing = lookup(map, key.name);
    if (!existing.IsSequence() || existing.size() == 0) {
      fail("'" + prefix(i + 1) + "' is not in the file, or not a list with entries; --set can change entries of a "
           "list but not add them");
    }
    return existing;
  }

  std::size_t index_at(std::size_t i, std::size_t count) const {
    const auto index = parse_index(segments_[i]);
    if (!index || *index >= count) {
      fail("'" + segments_[i] + "' is not an index into " + prefix(i) + "; expected 0 to " + std::to_string(count - 1));
    }
    return *index;
  }

  // segments_[i] is the vector key, segments_[i + 1] the component.
  void walk_vector(YAML::Node map, const KeyShape& key, std::size_t i) {
    YAML::Node vector = existing_or_new_vector(map, key, i);
    const std::size_t index = index_at(i + 1, vector.size());
    if (!is_last(i + 1)) fail_below_value(i + 1);
    vector[index] = make_value();
  }

  YAML::Node existing_or_new_vector(YAML::Node map, const KeyShape& key, std::size_t i) {
    YAML::Node existing = lookup(map, key.name);
    if (existing.IsSequence()) return existing;
    const bool absent = !existing.IsDefined() || existing.IsNull();
    if (!absent && !(existing.IsScalar() && key.shape == Shape::ScalarOrVector)) {
      fail("'" + prefix(i + 1) + "' in the file is not a list; expected the file to have a list there");
    }
    const std::vector<double> defaults = key.default_vector(dimension_for_defaults(i));
    YAML::Node created = make_container(YAML::NodeType::Sequence);
    for (double component : defaults) created.push_back(format_number(component));
    // A single-number rotation is the angle about z, the last component.
    if (!absent) created[defaults.size() - 1] = existing.Scalar();
    map[key.name] = created;
    return created;
  }

  // segments_[i] indexes `list`; lists of numbers or of lists of numbers.
  void walk_list(YAML::Node list, std::size_t i) {
    const std::size_t index = index_at(i, list.size());
    YAML::Node element = list[index];
    if (is_last(i)) {
      if (element.IsSequence() || element.IsMap()) fail_not_a_value(i, "a list", "0");
      list[index] = make_value();
      return;
    }
    if (!element.IsSequence()) fail_below_value(i);
    walk_list(element, i + 1);
  }

  // The element of `list` that segments_[i] selects, by index or by name.
  YAML::Node select(const YAML::Node& list, std::size_t i, const std::string& what) const {
    const std::string& segment = segments_[i];
    if (parse_index(segment)) return list[index_at(i, list.size())];
    for (std::size_t k = 0; k < list.size(); ++k) {
      const YAML::Node name = lookup(list[k], "name");
      if (name.IsScalar() && name.Scalar() == segment) return list[k];
    }
    fail("no " + what + " named '" + segment + "' in " + prefix(i) + "; " +
         did_you_mean_or_list(segment, element_names(list), "names"));
  }

  const NodeTypeEntry& type_of(const YAML::Node& node, std::size_t i) const {
    const YAML::Node type = lookup(node, "type");
    const NodeTypeEntry* entry = type.IsScalar() ? find_node_type(type.Scalar()) : nullptr;
    if (entry == nullptr) {
      fail("the node " + prefix(i) + " has no valid type in the file; expected one of " + join(node_type_names()));
    }
    return *entry;
  }

  // segments_[i] names a key of `node` or one of its children.
  void walk_node(const YAML::Node& node, std::size_t i) {
    if (i >= segments_.size()) {
      fail("'" + prefix(i) + "' is a scene node, not a single value; expected a path to one of its values, e.g. " +
           prefix(i) + ".name");
    }
    if (!node.IsMap()) fail("'" + prefix(i) + "' in the file is not a scene node map");
    const NodeTypeEntry& entry = type_of(node, i);
    const std::string& segment = segments_[i];
    const KeyShape* key = node_common_schema().find(segment);
    if (key == nullptr) key = entry.schema.find(segment);
    if (key != nullptr) {
      walk_key(node, *key, i);
      return;
    }
    if (auto child = find_child(node, segment)) {
      walk_node(*child, i + 1);
      return;
    }
    if (segment == entry.name && !is_last(i)) {
      walk_type_key(node, entry, i + 1);
      return;
    }
    fail_unknown_in_node(node, entry, i);
  }

  // "scene.tank.box.max.1", spelt like the struct (node.box.max): the type name before its own key.
  void walk_type_key(const YAML::Node& node, const NodeTypeEntry& entry, std::size_t i) {
    const KeyShape* key = entry.schema.find(segments_[i]);
    if (key == nullptr) {
      fail("unknown key '" + segments_[i] + "' in " + entry.name + " node " + prefix(i - 1) + "; " +
           did_you_mean_or_list(segments_[i], entry.schema.names(), "allowed keys"));
    }
    walk_key(node, *key, i);
  }

  std::optional<YAML::Node> find_child(const YAML::Node& node, const std::string& segment) const {
    const YAML::Node children = lookup(node, "children");
    if (!children.IsSequence()) return std::nullopt;
    if (const auto index = parse_index(segment)) {
      if (*index < children.size()) return children[*index];
      return std::nullopt;
    }
    for (std::size_t k = 0; k < children.size(); ++k) {
      const YAML::Node name = lookup(children[k], "name");
      if (name.IsScalar() && name.Scalar() == segment) return children[k];
    }
    return std::nullopt;
  }

  [[noreturn]] void fail_unknown_in_node(const YAML::Node& node, const NodeTypeEntry& entry, std::size_t i) const {
    std::vector<std::string> candidates = node_common_schema().names();
    for (const std::string& key : entry.schema.names()) candidates.push_back(key);
    const YAML::Node children = lookup(node, "children");
    if (children.IsSequence()) {
      for (const std::string& name : element_names(children)) candidates.push_back(name);
    }
    fail("no key or child node '" + segments_[i] + "' in " + entry.name + " node " + prefix(i) + "; " +
         did_you_mean_or_list(segments_[i], candidates, "keys and children"));
  }

  const Override& override_;
  std::vector<std::string> segments_;
  Source& source_;
  YAML::Node root_;
};

}  // namespace

void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides, Source& source) {
  for (const Override& override_value : overrides) OverrideWalk(override_value, source).apply(root);
}

}  // namespace inundate::scenarios
