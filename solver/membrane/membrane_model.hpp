#pragma once
// The OIF elastic membrane of one cell type: the relaxed reference plus the
// coefficients. Stateless between calls, so one model serves any number of
// cells and any number of threads.
#include <span>

#include "solver/membrane/membrane_diagnostics.hpp"
#include "solver/membrane/membrane_params.hpp"
#include "solver/membrane/membrane_reference.hpp"
#include "solver/membrane/stiffness_bound.hpp"
#include "solver/mesh/mesh.hpp"

namespace cytosol {

class MembraneModel {
 public:
  // The mesh as generated or loaded is the relaxed state. Throws
  // std::invalid_argument for a bad mesh or a negative coefficient.
  MembraneModel(const Mesh& relaxed, const MembraneParams& params);

  int nodes() const { return ref_.nodes(); }
  const MembraneReference& reference() const { return ref_; }
  const MembraneParams& params() const { return params_; }
  // At the relaxed state; see stiffness_bound.hpp.
  const StiffnessBound& stiffness() const { return stiffness_; }

  // Adds every term with a non-zero coefficient to f (nN) for one cell at x
  // (um) moving with v (um/us). x, f have nodes() entries; so has v, which may
  // be empty when k_visc = 0. Throws std::invalid_argument on a size mismatch.
  // Positions are unwrapped (the cell is not cut by a periodic boundary).
  void add_forces(std::span<const Vec3> x, std::span<const Vec3> v, std::span<Vec3> f) const;

  // The terms that have one: stretching, bending, volume and the gradient form of local
  // area (LocalAreaForm), nN um (1e-15 J).
  double energy(std::span<const Vec3> x) const;

  MembraneDiagnostics diagnostics(std::span<const Vec3> x) const { return diagnose(ref_, x); }

 private:
  MembraneReference ref_;
  MembraneParams params_;
  StiffnessBound stiffness_;
};

}  // namespace cytosol
