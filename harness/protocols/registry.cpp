#include "harness/protocols/registry.hpp"

#include <algorithm>

namespace cytosol::harness {

const std::vector<ProtocolSpec>& protocols() {
  static const std::vector<ProtocolSpec> all = {
      mirrored_couette_protocol(),
      phi_overlap_protocol(),
      parallel_plates_protocol(),
      drag_sphere_protocol(),
      drag_in_suspension_protocol(),
      optical_tweezers_protocol(),
      conservation_drift_protocol(),
  };
  return all;
}

const ProtocolSpec* find_protocol(const std::string& name) {
  for (const auto& p : protocols())
    if (p.name == name) return &p;
  return nullptr;
}

bool Params::has_effect(const std::string& e) const {
  return std::find(effects_.begin(), effects_.end(), e) != effects_.end();
}

}  // namespace cytosol::harness
