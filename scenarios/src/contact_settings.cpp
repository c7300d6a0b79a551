#include "contact_settings.hpp"

#include <algorithm>

#include "scene_reader.hpp"

namespace inundate::scenarios {
namespace {

void check_friction_order(const MapView& map, const ContactMaterialSettings& m) {
  if (m.kinetic_friction <= m.static_friction) return;
  const auto at = map.find("kinetic_friction");
  (at ? *at : map.value())
      .fail("kinetic_friction " + format_number(m.kinetic_friction) + " exceeds static_friction " +
            format_number(m.static_friction) + "; expected 0 <= kinetic_friction <= static_friction");
}

std::vector<Field<ContactMaterialSettings>> material_fields() {
  using M = ContactMaterialSettings;
  return {number_field("restitution", &M::restitution, Range::closed(0, 1)),
          number_field("static_friction", &M::static_friction, Range::non_negative()),
          number_field("kinetic_friction", &M::kinetic_friction, Range::non_negative())};
}

Field<ContactPairSpec> materials_field() {
  Field<ContactPairSpec> field;
  field.shape = {"materials", Shape::List, true, "a list of two material names"};
  field.read = [](const Value& value, ContactPairSpec& pair) {
    if (!value.is_list() || value.size() != 2)
      value.fail("expected a list of two material names (the same name twice for a material against itself), got " +
                 value.describe());
    pair.materials.clear();
    for (const Value& element : value.elements()) pair.materials.push_back(read_string(element));
  };
  field.write = [](YAML::Emitter& out, const ContactPairSpec& pair, int) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const std::string& m : pair.materials) out << m;
    out << YAML::EndSeq;
  };
  return field;
}

const Section<ContactPairSpec>& pair_section() {
  static const Section<ContactPairSpec> section = [] {
    std::vector<Field<ContactPairSpec>> fields{name_field("name", &ContactPairSpec::name, Need::Required),
                                               materials_field()};
    for (auto& f : material_fields()) fields.push_back(part_field(&ContactPairSpec::material, f));
    return Section<ContactPairSpec>("in a contact pair", std::move(fields),
                                    [](const MapView& map, const ContactPairSpec& p) { check_friction_order(map, p.material); });
  }();
  return section;
}

std::vector<ContactPairSpec> read_pairs(const Value& list) {
  if (list.is_null()) return {};
  if (!list.is_list()) list.fail("expected a list of contact pairs (maps with name, materials, ...), got " + list.describe());
  std::vector<ContactPairSpec> pairs;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Value entry(list.node()[i], list.child_path(path_label(list.node()[i], i)), list.where(), list.context());
    if (!entry.is_map()) entry.fail("expected a contact pair (a map with name, materials, ...), got " + entry.describe());
    ContactPairSpec spec;
    pair_section().read(MapView(entry, pair_section().schema().names(), "in contact pair " + entry.path()), spec);
    spec.source_line = entry.line();
    const Value name(lookup(entry.node(), "name"), entry.child_path("name"), entry.where(), entry.context());
    auto key = [](const ContactPairSpec& p) { return std::minmax(p.materials[0], p.materials[1]); };
    for (const ContactPairSpec& other : pairs) {
      if (other.name == spec.name)
        name.fail("duplicate contact pair name '" + spec.name + "' (also on line " + std::to_string(other.source_line) +
                  "); expected unique names");
      if (key(other) == key(spec))
        entry.fail("the materials " + spec.materials[0] + " and " + spec.materials[1] + " are already paired on line " +
                   std::to_string(other.source_line) + "; expected each pair once");
    }
    pairs.push_back(spec);
  }
  return pairs;
}

Field<ContactSettings> pairs_field() {
  Field<ContactSettings> field;
  field.shape = {"pairs", Shape::NamedList, false, "a list of contact pairs", &pair_section().schema()};
  field.read = [](const Value& value, ContactSettings& c) { c.pairs = read_pairs(value); };
  field.write = [](YAML::Emitter& out, const ContactSettings& c, int dimension) {
    write_section_list(out, c.pairs, pair_section(), dimension);
  };
  field.written_if = [](const ContactSettings& c) { return !c.pairs.empty(); };
  return field;
}

const Section<ContactSettings>& contacts_section() {
  static const Section<ContactSettings> section = [] {
    std::vector<Field<ContactSettings>> fields;
    for (auto& f : material_fields()) fields.push_back(part_field(&ContactSettings::fallback, f));
    fields.push_back(pairs_field());
    return Section<ContactSettings>("in contacts", std::move(fields),
                                    [](const MapView& map, const ContactSettings& c) { check_friction_order(map, c.fallback); });
  }();
  return section;
}

void collect_materials(const std::vector<SceneNode>& nodes, std::vector<std::string>& out) {
  for (const SceneNode& n : nodes) {
    if (n.type == NodeType::Debris && std::find(out.begin(), out.end(), n.debris.material) == out.end())
      out.push_back(n.debris.material);
    collect_materials(n.children, out);
  }
}

}  // namespace

Field<Scenario> contacts_field() {
  Field<Scenario> field;
  field.shape = {"contacts", Shape::Map, false, "a map", &contacts_section().schema()};
  // After the scene (the table's order): every name a pair gives must be a debris node's material or `walls`.
  field.read = [](const Value& value, Scenario& s) {
    contacts_section().read(value, s.contacts);
    std::vector<std::string> known{kStaticMaterial};
    collect_materials(s.scene, known);
    const Value pairs(lookup(value.node(), "pairs"), value.child_path("pairs"), value.where(), value.context());
    for (std::size_t i = 0; i < s.contacts.pairs.size(); ++i) {
      const Value entry(pairs.node()[i], pairs.child_path(path_label(pairs.node()[i], i)), pairs.where(), pairs.context());
      const Value list(lookup(entry.node(), "materials"), entry.child_path("materials"), entry.where(), entry.context());
      for (const Value& element : list.elements()) {
        const std::string m = read_string(element);
        if (std::find(known.begin(), known.end(), m) == known.end())
          element.fail("unknown material '" + m + "' (no debris node has it); " +
                       did_you_mean_or_list(m, known, "expected one of"));
      }
    }
  };
  field.set_default = [](Scenario& s, int dimension) { contacts_section().set_defaults(s.contacts, dimension); };
  field.write = [](YAML::Emitter& out, const Scenario& s, int dimension) {
    out << YAML::BeginMap;
    contacts_section().write(out, s.contacts, dimension);
    out << YAML::EndMap;
  };
  return field;
}

}  // namespace inundate::scenarios
