#pragma once
// The shape of the scenario format, as data: which keys each map has and what kind of value each holds.
// Readers check files against it; overrides navigate it to find (or create) the value a path names.
#include <string>
#include <string_view>
#include <vector>

namespace inundate::scenarios {

enum class Shape {
  Scalar,          // one number, string, true/false or choice
  Vector,          // a list of numbers of a fixed length (`default_vector` gives length and defaults)
  ScalarOrVector,  // rotation: one number (2D) or a list of 3
  List,            // any other list (open_faces, polygon vertices); overrides address existing elements
  Map,             // a nested map with the keys of `nested`
  NamedList,       // a list of maps with the keys of `nested`, selected by index or by their `name`
  NodeList,        // scene nodes, selected by index or name
};

// The default components of a vector key for a scenario of the given dimension.
using VectorDefault = std::vector<double> (*)(int dimension);

struct MapSchema;

struct KeyShape {
  std::string name;
  Shape shape = Shape::Scalar;
  bool required = false;
  std::string expected;                    // what the value must be, for messages: "a number with dx > 0"
  const MapSchema* nested = nullptr;       // Map and NamedList
  VectorDefault default_vector = nullptr;  // Vector and ScalarOrVector
};

struct MapSchema {
  std::string title;  // places the map in messages: "in solver"
  std::vector<KeyShape> keys;

  const KeyShape* find(std::string_view name) const {
    for (const KeyShape& key : keys) {
      if (key.name == name) return &key;
    }
    return nullptr;
  }

  std::vector<std::string> names() const {
    std::vector<std::string> result;
    for (const KeyShape& key : keys) result.push_back(key.name);
    return result;
  }
};

}  // namespace inundate::scenarios
