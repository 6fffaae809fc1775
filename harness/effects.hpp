#pragma once
// The effects a case may name in its `effects` list: each effect's name (the one its class
// gives itself, Effect::name(), which the result lists and times) and what it is. The case
// parser, docs/cases.md and the protocols' effect lists read this registry; a new effect takes
// one registration line in effects.cpp.
#include <string>
#include <string_view>
#include <vector>

namespace cytosol::harness {

struct EffectEntry {
  std::string name;
  std::string doc;
};

// Every registered effect, in registration order.
const std::vector<EffectEntry>& effects();
const EffectEntry* find_effect(std::string_view name);
// Adds an effect (a test's, or one built outside the solver); throws std::logic_error for a
// name already taken.
void register_effect(EffectEntry e);

// For a name cases used before: what to write instead. Empty for any other name.
std::string renamed_effect(std::string_view name);

}  // namespace cytosol::harness
