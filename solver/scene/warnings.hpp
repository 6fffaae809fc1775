#pragma once
// Build-time warnings: conditions a scene runs with but that cost accuracy.
#include <cmath>
#include <string>
#include <string_view>

namespace cytosol {

// Above lattice Mach 0.1 the LB compressibility error (of order Ma^2) passes 1%.
constexpr double kMachWarning = 0.1;
// Ma = |u| / c_s with c_s = 1 / sqrt(3), u in lattice units.
inline double lattice_mach(double u_lattice) { return std::abs(u_lattice) * std::sqrt(3.0); }

// "<what> reaches lattice Mach 0.17 (above 0.1: ...)", or "" at or below 0.1.
std::string mach_warning(double u_lattice, std::string_view what);

// Logs one warning on stderr ("cytosol: warning: ...").
void warn(const std::string& message);

}  // namespace cytosol
