#pragma once
// Writing values in the form the reader accepts, numbers exactly (shortest round-trip text).
#include <yaml-cpp/yaml.h>

#include <cstddef>

#include "inundate/scenarios/scenario.hpp"

namespace inundate::scenarios {

void emit_number(YAML::Emitter& out, double value);
void emit_integer(YAML::Emitter& out, int value);
void emit_bool(YAML::Emitter& out, bool value);
// The first `count` components as a flow list: [0, -9.81].
void emit_vector(YAML::Emitter& out, const Vec& vector, std::size_t count);

}  // namespace inundate::scenarios
