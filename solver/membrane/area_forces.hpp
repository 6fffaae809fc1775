#pragma once
// OIF area terms, per triangle T with centroid h and m_i = h - x_i:
//   local:  F_i = k_al (A_T - A0_T) / (|m_1|^2 + |m_2|^2 + |m_3|^2) m_i
//   global: F_i = k_ag A_T (S - S0) / S0 / (|m_1|^2 + |m_2|^2 + |m_3|^2) m_i
// Not gradients of an energy (OIF's definition): they push the nodes of a
// too-large triangle towards its centroid. Each sums to zero force and torque
// per triangle, since sum m_i = 0 and sum x_i x m_i = 0.
#include <span>

#include "solver/membrane/membrane_reference.hpp"

namespace cytosol {

// k_al in nN/um; adds to f (nN).
void add_local_area_forces(const MembraneReference& ref, double k_al, std::span<const Vec3> x,
                           std::span<Vec3> f);

// k_ag in nN/um; area_um2 is the cell's current total area S.
void add_global_area_forces(const MembraneReference& ref, double k_ag, double area_um2,
                            std::span<const Vec3> x, std::span<Vec3> f);

}  // namespace cytosol
