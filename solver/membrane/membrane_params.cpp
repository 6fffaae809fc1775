#include "solver/membrane/membrane_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace cytosol {

void validate(const MembraneParams& p) {
  const std::pair<const char*, double> named[] = {
      {"k_s", p.k_s},   {"k_slin", p.k_slin}, {"k_b", p.k_b},      {"k_al", p.k_al},
      {"k_ag", p.k_ag}, {"k_v", p.k_v},       {"k_visc", p.k_visc}};
  for (const auto& [name, value] : named)
    if (!std::isfinite(value) || value < 0.0)
      throw std::invalid_argument(std::string("membrane ") + name +
                                  " must be finite and >= 0, got " + std::to_string(value));
}

}  // namespace cytosol
