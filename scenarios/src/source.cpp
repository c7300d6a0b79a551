#include "source.hpp"

#include "inundate/scenarios/scenario_loader.hpp"

namespace inundate::scenarios {

namespace {

Location location_of(const YAML::Mark& mark) { return Location{mark.line + 1, mark.column + 1, {}}; }

}  // namespace

void Source::record_override(const YAML::Node& node, const std::string& override_path) {
  overridden_.emplace_back(node, override_path);
}

Location Source::locate(const YAML::Node& node, const Location& fallback) const {
  for (const auto& [overridden, path] : overridden_) {
    if (overridden.is(node)) return Location{0, 0, path};
  }
  const YAML::Mark mark = node.Mark();
  // A null value's mark is where the next token starts (often the next line), so the key's is better.
  if (mark.is_null() || node.IsNull()) return fallback;
  return location_of(mark);
}

void Source::fail(const Location& where, const std::string& key_path, const std::string& message) const {
  if (!where.override_path.empty()) throw ScenarioError(file_name_, 0, 0, where.override_path, message);
  throw ScenarioError(file_name_, where.line, where.column, key_path, message);
}

YAML::Node parse_yaml_text(const std::string& text, const Source& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& error) {
    const Location where = error.mark.is_null() ? Location{1, 1, {}} : location_of(error.mark);
    source.fail(where, "",
                "invalid YAML: " + error.msg +
                    "; expected well-formed YAML (check indentation, ':' after keys and "
                    "matching brackets and quotes)");
  }
}

Value::Value(YAML::Node node, std::string path, const Location& fallback, const ReadContext& context)
    : node_(std::move(node)),
      path_(std::move(path)),
      where_(context.source.locate(node_, fallback)),
      context_(&context) {}

std::string Value::describe() const {
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  if (node_.IsSequence()) return "a list of " + std::to_string(node_.size());
  if (node_.IsMap()) return "a map";
  return "nothing";
}

std::string Value::child_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

Value Value::element(std::size_t index) const {
  return Value(node_[index], child_path(std::to_string(index)), where_, *context_);
}

std::vector<Value> Value::elements() const {
  std::vector<Value> result;
  result.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) result.push_back(element(i));
  return result;
}

void Value::fail(const std::string& message) const { context_->source.fail(where_, path_, message); }

}  // namespace inundate::scenarios
