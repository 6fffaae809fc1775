// Membrane viscosity (beyond the paper): dissipative, momentum conserving,
// blind to rigid motion.
#include <gtest/gtest.h>

#include "tests/membrane/membrane_test_support.hpp"

namespace cytosol {
namespace {

using namespace testing_support;

class Viscosity : public testing::Test {
 protected:
  Mesh rbc = make_rbc();
  MembraneModel model{rbc, MembraneParams{.k_visc = 1.5}};
  std::vector<Vec3> x = perturbed(rbc.nodes, 0.05, 21);
};

TEST_F(Viscosity, DissipatesForRandomVelocities) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    const auto v = random_vectors(x.size(), 1.0, seed);
    const auto f = forces(model, x, v);
    double power = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) power += f[i].dot(v[i]);
    EXPECT_LT(power, 0.0);
  }
}

TEST_F(Viscosity, ConservesMomentum) {
  const auto f = forces(model, x, random_vectors(x.size(), 1.0, 4));
  EXPECT_LT(net_force(f).norm(), 1e-12 * max_norm(f) * f.size());
}

TEST_F(Viscosity, VanishesUnderRigidMotion) {
  const Vec3 omega(0.2, 0.9, -0.4), u(-3, 1, 2);
  std::vector<Vec3> v;
  for (const Vec3& p : x) v.push_back(u + omega.cross(p));
  EXPECT_LT(max_norm(forces(model, x, v)), 1e-12);
}

TEST_F(Viscosity, NeedsVelocities) {
  std::vector<Vec3> f(x.size(), Vec3::Zero());
  EXPECT_THROW(model.add_forces(x, {}, f), std::invalid_argument);
}

}  // namespace
}  // namespace cytosol
