#include "solver/scene/warnings.hpp"

#include <cstdio>
#include <sstream>

namespace cytosol {

std::string mach_warning(double u_lattice, std::string_view what) {
  const double ma = lattice_mach(u_lattice);
  if (!(ma > kMachWarning)) return {};
  std::ostringstream m;
  m.precision(3);
  m << what << " reaches lattice Mach " << ma << " (above " << kMachWarning
    << ": compressibility errors of order Ma^2; lower dt_us or the driving)";
  return m.str();
}

void warn(const std::string& message) {
  std::fprintf(stderr, "cytosol: warning: %s\n", message.c_str());
}

}  // namespace cytosol
