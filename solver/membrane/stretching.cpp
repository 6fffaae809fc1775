#include "solver/membrane/stretching.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace cytosol {
namespace {

// Nodes and weights on [-1, 1] by Newton iteration on P_n; the integrand is
// smooth for lambda > 0, so 16 points reach round-off for any sane strain.
struct GaussLegendre {
  static constexpr int n = 16;
  std::array<double, n> x{}, w{};
  GaussLegendre() {
    for (int i = 0; i < n; ++i) {
      double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double dp = 1.0;
      for (int iter = 0; iter < 100; ++iter) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const double pk = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = pk;
        }
        dp = n * (z * p1 - p0) / (z * z - 1.0);
        const double step = p1 / dp;
        z -= step;
        if (std::abs(step) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};

}  // namespace

double stretching_bond_energy(double length_um, double r0_um, double k_s, double k_slin) {
  static const GaussLegendre rule;
  const double dr = length_um - r0_um;
  double kappa_part = 0.0;
  // int_r0^L kappa(l / r0) (l - r0) dl with l = r0 + dr (1 + x) / 2.
  for (int i = 0; i < GaussLegendre::n; ++i) {
    const double offset = 0.5 * dr * (1.0 + rule.x[i]);
    kappa_part += rule.w[i] * oif_kappa((r0_um + offset) / r0_um) * offset;
  }
  return 0.5 * k_slin * dr * dr + k_s * 0.5 * dr * kappa_part;
}

double stretching_energy(const MembraneReference& ref, double k_s, double k_slin,
                         std::span<const Vec3> x) {
  double sum = 0.0;
  for (std::size_t i = 0; i < ref.edges.size(); ++i) {
    const EdgeWings& e = ref.edges[i];
    sum += stretching_bond_energy((x[e.b] - x[e.c]).norm(), ref.r0_um[i], k_s, k_slin);
  }
  return sum;
}

}  // namespace cytosol
