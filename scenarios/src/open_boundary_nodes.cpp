#include "open_boundary_nodes.hpp"

#include <string>
#include <vector>

#include "fields.hpp"

namespace inundate::scenarios {
namespace {

using O = OpenBoundaryNode;

// The vertical faces of the domain: open boundaries are side faces (the top is open anyway, the bottom is ground).
std::vector<std::string> side_faces(int dimension) {
  if (dimension == 2) return {"xmin", "xmax"};
  return {"xmin", "xmax", "ymin", "ymax"};
}

Field<O> face_field() {
  Field<O> field;
  field.shape = {"face", Shape::Scalar, true, "a vertical face of the domain: xmin or xmax (3D also ymin, ymax)"};
  field.read = [](const Value& value, O& o) {
    const std::string text = read_string(value);
    const std::vector<std::string> allowed = side_faces(value.dimension());
    for (const std::string& name : allowed)
      if (name == text) {
        o.face = text;
        return;
      }
    const bool vertical = text == (value.dimension() == 2 ? "ymin" : "zmin") || text == (value.dimension() == 2 ? "ymax" : "zmax");
    value.fail((vertical ? "face '" + text + "' is horizontal; an open boundary is a vertical face: "
                         : "unknown face '" + text + "'; ") +
               did_you_mean_or_list(text, allowed, "expected one of"));
  };
  field.write = [](YAML::Emitter& out, const O& o, int) { out << o.face; };
  return field;
}

Field<O> level_field(std::string note) {
  Field<O> field;
  field.shape = {"level", Shape::Scalar, false, "a number (" + note + ")"};
  field.read = [](const Value& value, O& o) { o.level = read_number(value); };
  field.write = [](YAML::Emitter& out, const O& o, int) { emit_number(out, *o.level); };
  field.written_if = [](const O& o) { return o.level.has_value(); };
  return field;
}

void forbid(const MapView& map, const char* key, const std::string& why) {
  if (const auto value = map.find(key)) value->fail(why);
}

void check_no_transform(const MapView& map, const SceneNode& node, const char* type) {
  const Transform& t = node.transform;
  for (int a = 0; a < 3; ++a)
    if (t.translation[a] != 0.0 || t.rotation_deg[a] != 0.0)
      if (const auto value = map.find("transform"))
        value->fail(std::string("a ") + type + " node lies on a face of the domain; expected no transform");
}

void check_inflow(const MapView& map, const O& o) {
  if (o.file.empty()) {
    map.require("level", "a number (the water level at the face, local vertical coordinate), required without file");
    map.require("velocity", "a number (m/s into the domain, normal to the face), required without file");
  } else {
    for (const char* key : {"level", "velocity", "tangential_velocity"})
      forbid(map, key, std::string(key) + " comes from the file with file: ...; expected no " + key + " beside file");
  }
  if (map.value().dimension() == 2 && o.tangential_velocity != 0.0)
    map.find("tangential_velocity")->fail("tangential_velocity is 3D only; expected none (or 0) in 2D");
}

const Section<O>& inflow_section() {
  const auto constants = std::function<bool(const O&)>([](const O& o) { return o.file.empty(); });
  const auto from_file = std::function<bool(const O&)>([](const O& o) { return !o.file.empty(); });
  static const Section<O> section(
      "in an inflow node",
      {
          face_field(),
          level_field("the water level at the face, local vertical coordinate"),
          written_when(number_field("velocity", &O::velocity, Range::any()), constants),
          written_when(number_field("tangential_velocity", &O::tangential_velocity, Range::any()),
                       std::function<bool(const O&)>([](const O& o) { return o.file.empty() && o.tangential_velocity != 0.0; })),
          written_when(file_field("file", &O::file, "CSV of time,level,velocity[,tangential_velocity] rows"), from_file),
          number_field("width", &O::width, Range::non_negative()),
      },
      check_inflow);
  return section;
}

const Section<O>& outflow_section() {
  static const Section<O> section(
      "in an outflow node",
      {
          face_field(),
          level_field("a fixed water level for the buffer's pressure; none: the buffer's own level"),
          number_field("width", &O::width, Range::non_negative()),
      });
  return section;
}

NodeTypeEntry open_entry(const char* name, NodeType type, const Section<O>& section) {
  NodeTypeEntry entry;
  entry.name = name;
  entry.type = type;
  entry.schema = section.schema();
  entry.read = [&section, name](const MapView& map, SceneNode& node) {
    check_no_transform(map, node, name);
    section.read(map, node.open_boundary);
  };
  entry.write = [&section](YAML::Emitter& out, const SceneNode& node, int dimension) {
    section.write(out, node.open_boundary, dimension);
  };
  entry.extent_points = [](const SceneNode&, int) { return std::vector<Vec>{}; };
  return entry;
}

}  // namespace

NodeTypeEntry inflow_entry() { return open_entry("inflow", NodeType::Inflow, inflow_section()); }
NodeTypeEntry outflow_entry() { return open_entry("outflow", NodeType::Outflow, outflow_section()); }

}  // namespace inundate::scenarios
