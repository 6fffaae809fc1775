#include "harness/protocols/registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "harness/effects.hpp"

namespace cytosol::harness {
namespace {

// A protocol builds only registered effects, and its name is its own.
void add(std::deque<ProtocolSpec>& to, ProtocolSpec s) {
  for (const auto* list : {&s.required_effects, &s.optional_effects})
    for (const auto& e : *list)
      if (!find_effect(e))
        throw std::logic_error("protocol " + s.name + " names the unregistered effect " + e);
  if (std::any_of(to.begin(), to.end(), [&](const ProtocolSpec& p) { return p.name == s.name; }))
    throw std::logic_error("protocol " + s.name + " is registered twice");
  to.push_back(std::move(s));
}

std::deque<ProtocolSpec>& registry() {
  static std::deque<ProtocolSpec> all = [] {
    std::deque<ProtocolSpec> built_in;
    for (auto make : {
             mirrored_couette_protocol,
             phi_overlap_protocol,
             parallel_plates_protocol,
             drag_sphere_protocol,
             drag_in_suspension_protocol,
             optical_tweezers_protocol,
             conservation_drift_protocol,
         })
      add(built_in, make());
    return built_in;
  }();
  return all;
}

}  // namespace

const std::deque<ProtocolSpec>& protocols() { return registry(); }

void register_protocol(ProtocolSpec s) { add(registry(), std::move(s)); }

const ProtocolSpec* find_protocol(const std::string& name) {
  for (const auto& p : protocols())
    if (p.name == name) return &p;
  return nullptr;
}

bool Params::has_effect(const std::string& e) const {
  return std::find(effects_.begin(), effects_.end(), e) != effects_.end();
}

}  // namespace cytosol::harness
