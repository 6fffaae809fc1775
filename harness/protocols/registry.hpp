#pragma once
// One line per protocol: its spec-making function (listed again in registry.cpp).
#include "harness/protocol.hpp"

namespace cytosol::harness {
ProtocolSpec mirrored_couette_protocol();
ProtocolSpec phi_overlap_protocol();
ProtocolSpec parallel_plates_protocol();
ProtocolSpec drag_sphere_protocol();
ProtocolSpec drag_in_suspension_protocol();
ProtocolSpec optical_tweezers_protocol();
ProtocolSpec conservation_drift_protocol();
}  // namespace cytosol::harness
