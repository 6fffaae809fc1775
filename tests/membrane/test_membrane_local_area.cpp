// The local-area forms (LocalAreaForm): on equilateral triangles oif and gradient differ only
// by A / A0 (oif divides by the current sum |m|^2, the gradient by A0), hybrid is oif on
// dilated and gradient on compressed triangles, and
// on a compressed sliver the oif form stretches the long edge while the gradient form
// restores the area.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/membrane/area_forces.hpp"
#include "solver/mesh/triangle_geometry.hpp"
#include "tests/membrane/membrane_test_support.hpp"

namespace cytosol {
namespace {

using namespace testing_support;

MembraneParams local_area_only(LocalAreaForm form) {
  MembraneParams p;
  p.k_al = 0.09;
  p.local_area = form;
  return p;
}

TEST(LocalAreaForms, DifferByTheAreaRatioOnAScaledIcosahedron) {
  const Mesh ico = make_sphere(1.0, 12);  // 20 equilateral triangles
  std::vector<Vec3> x = ico.nodes;
  for (double scale : {0.8, 1.25}) {
    SCOPED_TRACE(scale);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = scale * ico.nodes[i];
    const auto oif = forces(MembraneModel(ico, local_area_only(LocalAreaForm::oif)), x, {});
    const auto grad = forces(MembraneModel(ico, local_area_only(LocalAreaForm::gradient)), x, {});
    const auto hybrid = forces(MembraneModel(ico, local_area_only(LocalAreaForm::hybrid)), x, {});
    const auto& hybrid_expected = scale > 1.0 ? oif : grad;
    ASSERT_GT(max_norm(oif), 1e-3);
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_LT((scale * scale * oif[i] - grad[i]).norm(), 1e-12 * max_norm(oif)) << "node " << i;
      EXPECT_EQ(hybrid[i], hybrid_expected[i]) << "node " << i;
    }
  }
}

TEST(LocalAreaForms, GradientAndHybridSumToZeroForceAndTorque) {
  const Mesh rbc = make_rbc(92);
  const auto x = perturbed(rbc.nodes, 0.1, 4);
  for (LocalAreaForm form : {LocalAreaForm::gradient, LocalAreaForm::hybrid}) {
    const auto f = forces(MembraneModel(rbc, local_area_only(form)), x, {});
    Vec3 net = Vec3::Zero(), torque = Vec3::Zero();
    for (std::size_t i = 0; i < x.size(); ++i) net += f[i], torque += x[i].cross(f[i]);
    ASSERT_GT(max_norm(f), 1e-4);
    EXPECT_LT(net.norm(), 1e-14);
    EXPECT_LT(torque.norm(), 1e-13);
  }
}

// One triangle relaxed equilateral (edge 0.4 um), now a sliver at 0.36 of its area, as the
// filled cell's face reaches in the release (rbc_release notes).
struct Sliver {
  MembraneReference ref;
  std::vector<Vec3> x{Vec3(-0.5, 0, 0), Vec3(0.5, 0, 0), Vec3(0, 0.05, 0)};
  Sliver() {
    ref.triangles = {Triangle{0, 1, 2}};
    ref.A0_um2 = {std::sqrt(3.0) / 4 * 0.4 * 0.4};
  }
  std::vector<Vec3> force(LocalAreaForm form) const {
    std::vector<Vec3> f(3, Vec3::Zero());
    add_local_area_forces(ref, 0.09, form, x, f);
    return f;
  }
  // cos of the angle between the force and the area gradient, over the three nodes.
  double area_alignment(const std::vector<Vec3>& f) const {
    double fg = 0, ff = 0, gg = 0;
    for (int i = 0; i < 3; ++i) {
      const Vec3 g = triangle_area_gradient(x[i], x[(i + 1) % 3], x[(i + 2) % 3]);
      fg += f[i].dot(g), ff += f[i].squaredNorm(), gg += g.squaredNorm();
    }
    return fg / std::sqrt(ff * gg);
  }
  // Rate of lengthening of the long edge 0-1 per unit force.
  double long_edge_share(const std::vector<Vec3>& f) const {
    const double ff = f[0].squaredNorm() + f[1].squaredNorm() + f[2].squaredNorm();
    return (f[1] - f[0]).dot((x[1] - x[0]).normalized()) / std::sqrt(ff);
  }
};

TEST(LocalAreaForms, OnACompressedSliverOifStretchesTheLongEdgeAndGradientRestoresArea) {
  const Sliver s;
  const auto oif = s.force(LocalAreaForm::oif), grad = s.force(LocalAreaForm::gradient);
  EXPECT_EQ(s.force(LocalAreaForm::hybrid), grad);  // compressed: the gradient
  EXPECT_NEAR(s.area_alignment(grad), 1.0, 1e-12);
  EXPECT_LT(s.area_alignment(oif), 0.3);
  EXPECT_GT(s.long_edge_share(oif), 1.0);  // of at most sqrt(2): nearly all along the edge
  EXPECT_GT(s.long_edge_share(oif), 5.0 * s.long_edge_share(grad));
}

}  // namespace
}  // namespace cytosol
