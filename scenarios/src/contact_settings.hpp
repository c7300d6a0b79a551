#pragma once
// The scenario's `contacts` map: restitution and friction of debris contacts, a default and named pairs of
// materials (FORMAT.md, contacts). Read after the scene, whose debris materials the pairs must name.
#include "fields.hpp"
#include "inundate/scenarios/scenario.hpp"

namespace inundate::scenarios {

Field<Scenario> contacts_field();

}  // namespace inundate::scenarios
