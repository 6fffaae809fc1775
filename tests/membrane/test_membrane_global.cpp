// The non-gradient area terms and the volume term respond in the right
// direction: an inflated cell is pushed in, a deflated one out.
#include <gtest/gtest.h>

#include "tests/membrane/membrane_test_support.hpp"

namespace cytosol {
namespace {

using namespace testing_support;

// Every node's force points towards (sign -1) or away from (+1) the centre.
void expect_radial(const Mesh& relaxed, const MembraneParams& p, double scale, int sign) {
  const MembraneModel model(relaxed, p);
  std::vector<Vec3> x;
  for (const Vec3& x0 : relaxed.nodes) x.push_back(scale * x0);
  const auto f = forces(model, x, {});
  for (std::size_t i = 0; i < x.size(); ++i) ASSERT_GT(sign * f[i].dot(x[i]), 0.0) << "node " << i;
}

MembraneParams only(double MembraneParams::*k) {
  MembraneParams p;
  p.*k = 2.0;
  return p;
}

TEST(InflatedSphere, FeelsInwardVolumeGlobalAndLocalAreaForces) {
  const Mesh sphere = make_sphere(3.0, 304);
  for (auto k : {&MembraneParams::k_v, &MembraneParams::k_ag, &MembraneParams::k_al}) {
    expect_radial(sphere, only(k), 1.05, -1);
    expect_radial(sphere, only(k), 0.95, +1);
  }
}

TEST(InflatedRbc, FeelsInwardVolumeForce) {
  // On the biconcave shape the inflation direction is x itself; the volume
  // force pushes against it wherever the surface faces away from the centre.
  const Mesh rbc = make_rbc();
  const MembraneModel model(rbc, only(&MembraneParams::k_v));
  std::vector<Vec3> x;
  for (const Vec3& x0 : rbc.nodes) x.push_back(1.05 * x0);
  const auto f = forces(model, x, {});
  double work = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) work += f[i].dot(x[i]);
  EXPECT_LT(work, 0.0);
}

TEST(VolumeForce, HasTheOifMagnitude) {
  // Uniform inflation by s: V = s^3 V0, per node (1/3) k_v (V - V0) / V0 sum_T A_T n_in.
  const Mesh sphere = make_sphere(3.0, 1002);
  const MembraneModel model(sphere, only(&MembraneParams::k_v));
  const double s = 1.02;
  std::vector<Vec3> x;
  for (const Vec3& x0 : sphere.nodes) x.push_back(s * x0);
  const auto f = forces(model, x, {});
  double total = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) total += -f[i].dot(x[i].normalized());
  // sum over nodes of (1/3) sum_T A_T ~ S (all of it, each triangle's three nodes).
  const double expected = 2.0 * (s * s * s - 1.0) * s * s * model.reference().S0_um2;
  EXPECT_NEAR(total, expected, 0.01 * expected);
}

}  // namespace
}  // namespace cytosol
