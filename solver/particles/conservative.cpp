#include "solver/particles/conservative.hpp"

#include <sstream>
#include <stdexcept>

namespace cytosol::particles {
namespace {

template <std::size_t... I>
Conservative find_paper(std::string_view name, double r_h_um, std::index_sequence<I...>) {
  Conservative out;
  const bool found = ((name == std::variant_alternative_t<I, Conservative>::name &&
                       (out = std::variant_alternative_t<I, Conservative>::paper(r_h_um), true)) ||
                      ...);
  if (!found) {
    std::ostringstream msg;
    msg << "unknown conservative force '" << name << "', expected one of:";
    ((msg << ' ' << std::variant_alternative_t<I, Conservative>::name), ...);
    throw std::invalid_argument(msg.str());
  }
  return out;
}

}  // namespace

Conservative paper_conservative(std::string_view name, double r_h_um) {
  return find_paper(name, r_h_um, std::make_index_sequence<std::variant_size_v<Conservative>>{});
}

}  // namespace cytosol::particles
