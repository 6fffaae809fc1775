#pragma once
// OIF area terms, per triangle T with centroid h and m_i = h - x_i:
//   local:  F_i = k_al (A_T - A0_T) / (|m_1|^2 + |m_2|^2 + |m_3|^2) m_i
//   global: F_i = k_ag A_T (S - S0) / S0 / (|m_1|^2 + |m_2|^2 + |m_3|^2) m_i
// Not gradients of an energy (OIF's definition): they push the nodes of a
// too-large triangle towards its centroid. Each sums to zero force and torque
// per triangle, since sum m_i = 0 and sum x_i x m_i = 0.
#include <span>

#include "solver/membrane/cell_geometry.hpp"
#include "solver/membrane/membrane_params.hpp"
#include "solver/membrane/membrane_reference.hpp"

namespace cytosol {

// k_al in nN/um; adds to f (nN) in the chosen form (membrane_params.hpp): the oif form above,
// the gradient form, F_i = -dE/dx_i with E = sum_T (k_al / 4)(A_T - A0_T)^2 / A0_T (along each
// triangle's altitudes; on an equilateral triangle the oif force times A / A0), or hybrid,
// oif on the triangles with A >= A0 and the gradient on the others. This term alone, measuring
// the triangles itself; the membrane model runs it inside add_triangle_forces.
void add_local_area_forces(const MembraneReference& ref, double k_al, LocalAreaForm form,
                           std::span<const Vec3> x, std::span<Vec3> f);
// That E, nN um; the gradient form's energy.
double local_area_energy(const MembraneReference& ref, double k_al, std::span<const Vec3> x);

// The OIF terms that live on the triangles, in one pass: local area, global area (k_ag in
// nN/um) and volume (volume_force.hpp), from the cell's geometry g at x. Each triangle's nodes
// are read and its forces written once; where both area terms take the centroid form their
// strengths add. Adds to f (nN) the terms with a non-zero coefficient.
void add_triangle_forces(const MembraneReference& ref, const MembraneParams& p,
                         const CellGeometry& g, std::span<const Vec3> x, std::span<Vec3> f);

}  // namespace cytosol
