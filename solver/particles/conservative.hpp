#pragma once
// The catalogue of conservative DP-DP pair forces: one line per force in `Conservative`.
// A force is a functor with `name`, paper(r_h_um), cutoff_um(), force_nN(d), energy_nN_um(d)
// and stiffness_nN_per_um(d); see soft_sphere.hpp for the shape.
#include <string_view>
#include <variant>

#include "solver/particles/hat.hpp"
#include "solver/particles/soft_sphere.hpp"

namespace cytosol::particles {

// No conservative force (a DPD-only suspension).
struct NoConservative {
  static constexpr std::string_view name = "none";
  static NoConservative paper(double) { return {}; }
  double cutoff_um() const { return 0.0; }
  double force_nN(double) const { return 0.0; }
  double energy_nN_um(double) const { return 0.0; }
  double stiffness_nN_per_um(double) const { return 0.0; }
};

using Conservative = std::variant<NoConservative, SoftSphere, Hat>;

inline std::string_view name_of(const Conservative& c) {
  return std::visit([](const auto& f) { return f.name; }, c);
}
inline double cutoff_um(const Conservative& c) {
  return std::visit([](const auto& f) { return f.cutoff_um(); }, c);
}
// The force called `name` with the paper's parameters for DPs of radius r_h
// (throws std::invalid_argument naming the known forces).
Conservative paper_conservative(std::string_view name, double r_h_um);

inline bool is_none(const Conservative& c) { return std::holds_alternative<NoConservative>(c); }

// The distance taken as a typical contact for the stability bound and the relaxation's
// mobility: 10 % overlap of the two DPs' cutoff spheres.
inline double contact_distance_um(double cutoff_um) { return 0.9 * cutoff_um; }

}  // namespace cytosol::particles
