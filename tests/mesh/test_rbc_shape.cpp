// The 1002-node RBC against the analytic Evans-Fung surface, whose area and
// volume are integrated here by quadrature of the meridian.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "solver/mesh/make_rbc.hpp"
#include "solver/mesh/measures.hpp"
#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {
namespace {

struct Exact {
  double area_um2, volume_um3;
};

// Surface of revolution by the meridian angle t (rho = sin t): both halves,
// A = 2 int 2 pi r |(r', z')| dt, V = 2 int 2 pi r z r' dt (shells), by composite
// Simpson with central differences for the derivatives.
Exact evans_fung_by_quadrature(const EvansFung& s) {
  constexpr int n = 20000;
  const double h = 0.5 * std::numbers::pi / n, d = 1e-6;
  double area = 0.0, volume = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double t = k * h;
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const double dr = (s.r_um(t + d) - s.r_um(t - d)) / (2 * d);
    const double dz = (s.half_thickness_um(t + d) - s.half_thickness_um(t - d)) / (2 * d);
    const double r = s.r_um(t);
    area += w * 2.0 * std::numbers::pi * r * std::hypot(dr, dz);
    volume += w * 2.0 * std::numbers::pi * r * s.half_thickness_um(t) * dr;
  }
  return {2.0 * area * h / 3.0, 2.0 * volume * h / 3.0};
}

TEST(EvansFung, QuadratureGivesTheKnownCellSize) {
  const Exact e = evans_fung_by_quadrature(EvansFung{});
  EXPECT_NEAR(e.area_um2, 135.0, 2.0);   // ~135 um^2
  EXPECT_NEAR(e.volume_um3, 94.0, 1.0);  // ~94 um^3
}

TEST(Rbc, Mesh1002MatchesTheAnalyticShapeWithin1Percent) {
  const Mesh m = make_rbc();
  const Exact e = evans_fung_by_quadrature(EvansFung{});
  const AreaVolume av = area_and_volume(m);
  RecordProperty("area_um2", std::to_string(av.area_um2));
  RecordProperty("volume_um3", std::to_string(av.volume_um3));
  RecordProperty("mean_edge_um", std::to_string(mean_edge_length(m)));
  EXPECT_NEAR(av.area_um2, e.area_um2, 0.01 * e.area_um2);
  EXPECT_NEAR(av.volume_um3, e.volume_um3, 0.01 * e.volume_um3);
  EXPECT_NEAR(mean_edge_length(m), 0.4, 0.02);  // Section 5.4: 0.4 um
}

TEST(Rbc, NodesLieOnTheShapeWithShortAxisZ) {
  const EvansFung s;
  double r_max = 0.0, z_max = 0.0;
  for (const Vec3& x : make_rbc().nodes) {
    // sin t = r / R0 and cos t = z / ((R0 / 2) p(rho^2)): well conditioned up to the rim.
    const double sin_t = std::hypot(x.x(), x.y()) / s.R0_um;
    const double rho2 = sin_t * sin_t;
    const double cos_t = x.z() / (0.5 * s.R0_um * (s.c0 + s.c2 * rho2 + s.c4 * rho2 * rho2));
    EXPECT_NEAR(sin_t * sin_t + cos_t * cos_t, 1.0, 1e-12);
    r_max = std::max(r_max, sin_t * s.R0_um);
    z_max = std::max(z_max, std::abs(x.z()));
  }
  EXPECT_NEAR(2 * r_max, 7.82, 0.02);
  EXPECT_LT(z_max, 0.4 * r_max);
}

// 4 sqrt(3) A / (l1^2 + l2^2 + l3^2): 1 for an equilateral triangle.
TEST(Rbc, TrianglesStayWellShaped) {
  const Mesh m = make_rbc();
  double worst = 1.0;
  for (const Triangle& t : m.triangles) {
    const Vec3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]];
    const double l2 = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
    worst = std::min(worst, 4.0 * std::sqrt(3.0) * triangle_area(a, b, c) / l2);
  }
  RecordProperty("worst_shape_quality", std::to_string(worst));
  EXPECT_GT(worst, 0.85);
}

}  // namespace
}  // namespace cytosol
