#pragma once
// A map of the format as a table of fields, each knowing its key, how to read its value into a struct
// member, its default and how to write it back. One table serves reading, defaults, to_yaml and the
// schema that overrides navigate, so the four cannot drift apart.
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "emit.hpp"
#include "map_view.hpp"
#include "scalars.hpp"
#include "schema.hpp"
#include "source.hpp"
#include "suggestions.hpp"

namespace inundate::scenarios {

enum class Need { Optional, Required };

template <class T>
struct Field {
  KeyShape shape;
  std::function<void(const Value&, T&)> read;
  std::function<void(T&, int dimension)> set_default;                  // key absent; empty: the struct's default stands
  std::function<void(YAML::Emitter&, const T&, int dimension)> write;  // the value only
  std::function<bool(const T&)> written_if;                            // empty: always written
};

template <class T>
class Section {
 public:
  // Checks that involve several keys of the map, after all are read.
  using Check = std::function<void(const MapView&, const T&)>;

  Section(std::string title, std::vector<Field<T>> fields, Check check = {})
      : fields_(std::move(fields)), check_(std::move(check)) {
    schema_.title = std::move(title);
    for (const Field<T>& field : fields_) schema_.keys.push_back(field.shape);
  }

  const MapSchema& schema() const { return schema_; }

  void read(const Value& value, T& target) const { read(MapView(value, schema_.names(), schema_.title), target); }

  // Reads the fields of a map already checked for unknown keys (it may allow more keys than these).
  void read(const MapView& map, T& target) const {
    const int dimension = map.value().dimension();
    for (const Field<T>& field : fields_) {
      if (auto value = map.find(field.shape.name)) {
        field.read(*value, target);
      } else if (field.shape.required) {
        map.require(field.shape.name, field.shape.expected);
      } else if (field.set_default) {
        field.set_default(target, dimension);
      }
    }
    if (check_) check_(map, target);
  }

  void set_defaults(T& target, int dimension) const {
    for (const Field<T>& field : fields_) {
      if (field.set_default) field.set_default(target, dimension);
    }
  }

  // The keys and values, inside a map the caller opens.
  void write(YAML::Emitter& out, const T& source, int dimension) const {
    for (const Field<T>& field : fields_) {
      if (field.written_if && !field.written_if(source)) continue;
      out << YAML::Key << field.shape.name << YAML::Value;
      field.write(out, source, dimension);
    }
  }

 private:
  MapSchema schema_;
  std::vector<Field<T>> fields_;
  Check check_;
};

template <class E>
using Choices = std::vector<std::pair<std::string, E>>;

template <class E>
std::vector<std::string> choice_names(const Choices<E>& choices) {
  std::vector<std::string> names;
  for (const auto& choice : choices) names.push_back(choice.first);
  return names;
}

template <class E>
E read_choice(const Value& value, const Choices<E>& choices, std::string_view key) {
  const std::string text = read_string(value);
  for (const auto& [name, choice] : choices) {
    if (name == text) return choice;
  }
  value.fail("unknown " + std::string(key) + " '" + text + "'; " +
             did_you_mean_or_list(text, choice_names(choices), "expected one of"));
}

template <class E>
const std::string& choice_name(const Choices<E>& choices, E value) {
  for (const auto& choice : choices) {
    if (choice.second == value) return choice.first;
  }
  return choices.front().first;
}

inline std::vector<double> zeros(int dimension) {
  return std::vector<double>(static_cast<std::size_t>(dimension), 0.0);
}

inline Vec to_vec(const std::vector<double>& components) {
  Vec vector{0, 0, 0};
  for (std::size_t i = 0; i < components.size() && i < vector.size(); ++i) vector[i] = components[i];
  return vector;
}

template <class T>
Field<T> number_field(std::string key, double T::*member, Range range, Need need = Need::Optional) {
  Field<T> field;
  field.shape = {key, Shape::Scalar, need == Need::Required,
                 range.is_any() ? "a number" : "a number with " + range.describe(key)};
  field.read = [member, range, key](const Value& value, T& target) { target.*member = read_number(value, range, key); };
  field.write = [member](YAML::Emitter& out, const T& source, int) { emit_number(out, source.*member); };
  return field;
}

template <class T>
Field<T> integer_field(std::string key, int T::*member, Range range, Need need = Need::Optional) {
  Field<T> field;
  field.shape = {key, Shape::Scalar, need == Need::Required,
                 range.is_any() ? "an integer" : "an integer with " + range.describe(key)};
  field.read = [member, range, key](const Value& value, T& target) {
    target.*member = read_integer(value, range, key);
  };
  field.write = [member](YAML::Emitter& out, const T& source, int) { emit_integer(out, source.*member); };
  return field;
}

template <class T>
Field<T> bool_field(std::string key, bool T::*member) {
  Field<T> field;
  field.shape = {key, Shape::Scalar, false, "true or false"};
  field.read = [member](const Value& value, T& target) { target.*member = read_bool(value); };
  field.write = [member](YAML::Emitter& out, const T& source, int) { emit_bool(out, source.*member); };
  return field;
}

template <class T>
Field<T> string_field(std::string key, std::string T::*member, Need need = Need::Optional) {
  Field<T> field;
  field.shape = {key, Shape::Scalar, need == Need::Required, "a string"};
  field.read = [member](const Value& value, T& target) { target.*member = read_string(value); };
  field.write = [member](YAML::Emitter& out, const T& source, int) { out << source.*member; };
  return field;
}

// A name that --set paths can select by (see read_path_name).
template <class T>
Field<T> name_field(std::string key, std::string T::*member, Need need = Need::Optional) {
  Field<T> field = string_field(std::move(key), member, need);
  field.shape.expected = "a name without '.' that is not a number";
  field.read = [member](const Value& value, T& target) { target.*member = read_path_name(value); };
  return field;
}

template <class T, class E>
Field<T> choice_field(std::string key, E T::*member, Choices<E> choices, Need need = Need::Optional) {
  Field<T> field;
  field.shape = {key, Shape::Scalar, need == Need::Required, "one of " + join(choice_names(choices))};
  field.read = [member, choices, key](const Value& value, T& target) {
    target.*member = read_choice(value, choices, key);
  };
  field.write = [member, choices](YAML::Emitter& out, const T& source, int) {
    out << choice_name(choices, source.*member);
  };
  return field;
}

// A list of maps, each written by `section` ("[]" in flow style when empty).
template <class T>
void write_section_list(YAML::Emitter& out, const std::vector<T>& items, const Section<T>& section, int dimension) {
  if (items.empty()) out << YAML::Flow;
  out << YAML::BeginSeq;
  for (const T& item : items) {
    out << YAML::BeginMap;
    section.write(out, item, dimension);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

// A list of numbers whose length (and, when the key is absent, value) `defaults` gives per dimension.
template <class T>
Field<T> vector_field(std::string key, Vec T::*member, VectorDefault defaults, Need need = Need::Optional) {
  Field<T> field;
  field.shape = {key, Shape::Vector, need == Need::Required, "a list of one number per dimension", nullptr, defaults};
  field.read = [member, defaults](const Value& value, T& target) {
    target.*member = read_vector(value, defaults(value.dimension()).size(), "one per dimension");
  };
  if (need == Need::Optional) {
    field.set_default = [member, defaults](T& target, int dimension) { target.*member = to_vec(defaults(dimension)); };
  }
  field.write = [member, defaults](YAML::Emitter& out, const T& source, int dimension) {
    emit_vector(out, source.*member, defaults(dimension).size());
  };
  return field;
}

template <class T, class S>
Field<T> section_field(std::string key, S T::*member, const Section<S>& section, Need need = Need::Optional) {
  Field<T> field;
  field.shape = {key, Shape::Map, need == Need::Required, "a map", &section.schema()};
  field.read = [member, &section](const Value& value, T& target) { section.read(value, target.*member); };
  field.set_default = [member, &section](T& target, int dimension) { section.set_defaults(target.*member, dimension); };
  field.write = [member, &section](YAML::Emitter& out, const T& source, int dimension) {
    out << YAML::BeginMap;
    section.write(out, source.*member, dimension);
    out << YAML::EndMap;
  };
  return field;
}

// A nested map whose keys fill members of the same struct (buildings `height: {rule, attribute, ...}`).
template <class T>
Field<T> inline_section_field(std::string key, const Section<T>& section) {
  Field<T> field;
  field.shape = {key, Shape::Map, false, "a map", &section.schema()};
  field.read = [&section](const Value& value, T& target) { section.read(value, target); };
  field.set_default = [&section](T& target, int dimension) { section.set_defaults(target, dimension); };
  field.write = [&section](YAML::Emitter& out, const T& source, int dimension) {
    out << YAML::BeginMap;
    section.write(out, source, dimension);
    out << YAML::EndMap;
  };
  return field;
}

// An optional nested map: absent = nullopt, and then not written.
template <class T, class S>
Field<T> optional_section_field(std::string key, std::optional<S> T::*member, const Section<S>& section) {
  Field<T> field;
  field.shape = {key, Shape::Map, false, "a map", &section.schema()};
  field.read = [member, &section](const Value& value, T& target) {
    S part;
    section.read(value, part);
    target.*member = part;
  };
  field.write = [member, &section](YAML::Emitter& out, const T& source, int dimension) {
    out << YAML::BeginMap;
    section.write(out, *(source.*member), dimension);
    out << YAML::EndMap;
  };
  field.written_if = [member](const T& source) { return (source.*member).has_value(); };
  return field;
}

// A field of a struct held in member `part` of T, as a field of T (gauge nodes reuse the gauge fields).
template <class T, class P>
Field<T> part_field(P T::*part, Field<P> inner) {
  Field<T> field;
  field.shape = inner.shape;
  field.read = [part, read = inner.read](const Value& value, T& target) { read(value, target.*part); };
  if (inner.set_default) {
    field.set_default = [part, set = inner.set_default](T& target, int dimension) { set(target.*part, dimension); };
  }
  field.write = [part, write = inner.write](YAML::Emitter& out, const T& source, int dimension) {
    write(out, source.*part, dimension);
  };
  if (inner.written_if) {
    field.written_if = [part, when = inner.written_if](const T& source) { return when(source.*part); };
  }
  return field;
}

template <class T>
Field<T> written_when(Field<T> field, std::function<bool(const T&)> condition) {
  field.written_if = std::move(condition);
  return field;
}

using Point2 = std::array<double, 2>;

inline std::vector<double> two_zeros(int) { return {0.0, 0.0}; }

inline void emit_point2(YAML::Emitter& out, const Point2& point) { emit_vector(out, Vec{point[0], point[1], 0.0}, 2); }

// Exactly 2 numbers whatever the dimension (horizontal local x, y; origin easting, northing); `note`
// names them for messages: "x, y".
template <class T>
Field<T> point2_field(std::string key, Point2 T::*member, std::string note, Need need = Need::Optional) {
  Field<T> field;
  field.shape = {key, Shape::Vector, need == Need::Required, "a list of 2 numbers [" + note + "]", nullptr, two_zeros};
  field.read = [member, note](const Value& value, T& target) {
    const Vec read = read_vector(value, 2, note);
    target.*member = {read[0], read[1]};
  };
  field.write = [member](YAML::Emitter& out, const T& source, int) { emit_point2(out, source.*member); };
  return field;
}

template <class T>
Field<T> optional_point2_field(std::string key, std::optional<Point2> T::*member, std::string note) {
  Field<T> field;
  field.shape = {key, Shape::Vector, false, "a list of 2 numbers [" + note + "]", nullptr, two_zeros};
  field.read = [member, note](const Value& value, T& target) {
    const Vec read = read_vector(value, 2, note);
    target.*member = Point2{read[0], read[1]};
  };
  field.write = [member](YAML::Emitter& out, const T& source, int) { emit_point2(out, *(source.*member)); };
  field.written_if = [member](const T& source) { return (source.*member).has_value(); };
  return field;
}

// A file path, stored as written (resolve_path() makes it absolute); never empty.
template <class T>
Field<T> file_field(std::string key, std::string T::*member, std::string what, Need need = Need::Optional) {
  Field<T> field = string_field(std::move(key), member, need);
  field.shape.expected = "a file path (" + what + ")";
  field.read = [member, what](const Value& value, T& target) {
    target.*member = read_string(value);
    if ((target.*member).empty()) value.fail("the file name is empty; expected a file path (" + what + ")");
  };
  return field;
}

}  // namespace inundate::scenarios
