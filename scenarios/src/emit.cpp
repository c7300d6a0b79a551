#include "emit.hpp"

#include <string>

#include "scalars.hpp"

namespace inundate::scenarios {

void emit_number(YAML::Emitter& out, double value) { out << format_number(value); }

void emit_integer(YAML::Emitter& out, int value) { out << std::to_string(value); }

void emit_bool(YAML::Emitter& out, bool value) { out << (value ? "true" : "false"); }

void emit_vector(YAML::Emitter& out, const Vec& vector, std::size_t count) {
  out << YAML::Flow << YAML::BeginSeq;
  for (std::size_t i = 0; i < count; ++i) emit_number(out, vector[i]);
  out << YAML::EndSeq;
}

}  // namespace inundate::scenarios
