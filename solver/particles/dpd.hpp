#pragma once
// DPD dissipative pair force at kT = 0 (Section 4; ESPResSo's dpd with constant weight w = 1):
//   F_1 = -gamma_par (r_hat . v_12) r_hat - gamma_perp (v_12 - (r_hat . v_12) r_hat),  F_2 = -F_1,
// for d < c, with r_hat = (x_1 - x_2) / d and v_12 = v_1 - v_2. No random force.
// The paper uses one gamma_dpd = gamma_par = gamma_perp; they stay separate here.
// gamma in nN s/m (= pg/us in simulation units), v in um/us, F in nN.
#include <stdexcept>
#include <string_view>

#include "solver/core/vec.hpp"

namespace cytosol::particles {

struct DpdParams {
  double gamma_par = 3.0;   // Table 4
  double gamma_perp = 3.0;  // = gamma_par in the paper
  double cutoff_um = 0.4;   // c_DPD = 2 r_h
};

class DpdDissipative {
 public:
  static constexpr std::string_view name = "dpd";

  explicit DpdDissipative(const DpdParams& p) : p_(p) {
    if (!(p.gamma_par >= 0.0)) throw std::invalid_argument("dpd: gamma_par must be >= 0");
    if (!(p.gamma_perp >= 0.0)) throw std::invalid_argument("dpd: gamma_perp must be >= 0");
    if (!(p.cutoff_um > 0.0)) throw std::invalid_argument("dpd: cutoff_um must be > 0");
  }
  const DpdParams& params() const { return p_; }
  double cutoff_um() const { return p_.cutoff_um; }
  // gamma_dpd = 0 switches the force off (the conservative-only runs of Table A5).
  bool active() const { return p_.gamma_par > 0.0 || p_.gamma_perp > 0.0; }

  Vec3 force_nN(const Vec3& r_hat, double d_um, const Vec3& v12_um_us) const {
    if (d_um >= p_.cutoff_um) return Vec3::Zero();
    const double v_par = r_hat.dot(v12_um_us);
    return -(p_.gamma_par - p_.gamma_perp) * v_par * r_hat - p_.gamma_perp * v12_um_us;
  }

 private:
  DpdParams p_;
};

}  // namespace cytosol::particles
