#pragma once
// DPD dissipation between DPs and membrane nodes: particles/dpd.hpp's pair force between a DP
// and each node within its cutoff (c*, or the DP pairs' 2 r_h: ConfinementParams::c_dpd_um). The
// paper's DP-membrane force (Table A4) is F*_soft alone, central: a DP slides along a membrane with
// nothing but the fluid between them to drag it, so a DP suspension meets a dragged sphere with a
// slip boundary for its DPD stress. This is the membrane's tangential grip on the DPs it touches,
// beyond the paper (off unless asked for: ConfinementParams::gamma_dpd).
#include <span>

#include "solver/confinement/contact_list.hpp"
#include "solver/core/domain.hpp"
#include "solver/particles/dpd.hpp"

namespace cytosol::confinement {

// Adds F(x_dp - x_node, v_dp - v_node) to f_dp and its reaction to f_nodes, for every DP-node
// pair closer than dpd's cutoff; `near` lists the pairs at that cutoff or more.
void add_node_dissipation(const particles::DpdDissipative& dpd, const ContactList& near,
                          std::span<const Vec3> nodes_x, std::span<const Vec3> nodes_v,
                          const Domain& domain, std::span<const Vec3> dps_x,
                          std::span<const Vec3> dps_v, std::span<Vec3> f_dp,
                          std::span<Vec3> f_nodes);

}  // namespace cytosol::confinement
