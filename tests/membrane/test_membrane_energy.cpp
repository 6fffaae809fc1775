// The terms with an energy (stretching, linear stretching, bending, volume):
// force = -grad E against central finite differences on randomly perturbed meshes.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/membrane/stretching.hpp"
#include "tests/membrane/membrane_test_support.hpp"

namespace cytosol {
namespace {

using namespace testing_support;

TEST(Kappa, IsOneAtRestAndSoftensAwayFromIt) {
  EXPECT_DOUBLE_EQ(oif_kappa(1.0), 1.0);
  for (double lambda : {0.5, 0.8, 1.2, 2.0, 3.0}) EXPECT_LT(oif_kappa(lambda), 1.0) << lambda;
  EXPECT_NEAR(oif_kappa(2.0), (std::sqrt(2.0) + std::pow(2.0, -2.5)) / (2.0 + 0.125), 1e-15);
}

TEST(StretchingBond, EnergyDerivativeIsTheForceUpToLargeStrain) {
  const double r0 = 0.4, k_s = 0.7, k_slin = 0.2, h = 1e-6;
  for (double lambda : {0.3, 0.9, 1.0, 1.1, 2.0, 3.0, 5.0}) {
    const double L = lambda * r0;
    const double de = (stretching_bond_energy(L + h, r0, k_s, k_slin) -
                       stretching_bond_energy(L - h, r0, k_s, k_slin)) /
                      (2 * h);
    EXPECT_NEAR(de, (k_slin + k_s * oif_kappa(lambda)) * (L - r0), 1e-9) << lambda;
  }
  EXPECT_EQ(stretching_bond_energy(r0, r0, k_s, k_slin), 0.0);
  EXPECT_GT(stretching_bond_energy(0.5 * r0, r0, k_s, 0.0), 0.0);
}

struct EnergyCase {
  std::string term;
  MembraneParams params;
};

class EnergyTerm : public testing::TestWithParam<EnergyCase> {};

// Central differences of E over `coordinates` (every one when 0) against -f.
void expect_force_is_minus_gradient(const MembraneModel& model, std::vector<Vec3> x,
                                    std::size_t coordinates) {
  const auto f = forces(model, x, {});
  const double h = 1e-6, scale = max_norm(f);
  ASSERT_GT(scale, 1e-8);
  const std::size_t n = 3 * x.size();
  const std::size_t stride = coordinates == 0 ? 1 : n / coordinates;
  for (std::size_t q = 0; q < n; q += stride) {
    double& c = x[q / 3][q % 3];
    const double keep = c;
    c = keep + h;
    const double up = model.energy(x);
    c = keep - h;
    const double down = model.energy(x);
    c = keep;
    ASSERT_NEAR(-(up - down) / (2 * h), f[q / 3][q % 3], 1e-6 * scale) << "coordinate " << q;
  }
}

TEST_P(EnergyTerm, ForceIsMinusGradientOnPerturbedSmallMeshes) {
  for (const NamedMesh& m : small_meshes()) {
    SCOPED_TRACE(m.name);
    const MembraneModel model(m.mesh, GetParam().params);
    expect_force_is_minus_gradient(model, perturbed(m.mesh.nodes, 0.08, 3), 0);
  }
}

TEST_P(EnergyTerm, ForceIsMinusGradientOnThePaperRbc) {
  const Mesh rbc = make_rbc();
  const MembraneModel model(rbc, GetParam().params);
  expect_force_is_minus_gradient(model, perturbed(rbc.nodes, 0.04, 5), 150);
}

TEST_P(EnergyTerm, EnergyIsZeroAtRestAndPositiveWhenPerturbed) {
  const Mesh rbc = make_rbc(92);
  const MembraneModel model(rbc, GetParam().params);
  EXPECT_NEAR(model.energy(rbc.nodes), 0.0, 1e-20);
  EXPECT_GT(model.energy(perturbed(rbc.nodes, 0.05, 9)), 0.0);
}

MembraneParams with(double MembraneParams::*k, double value) {
  MembraneParams p;
  p.*k = value;
  return p;
}

MembraneParams gradient_local_area(double k_al) {
  MembraneParams p = with(&MembraneParams::k_al, k_al);
  p.local_area = LocalAreaForm::gradient;
  return p;
}

INSTANTIATE_TEST_SUITE_P(
    Oif, EnergyTerm,
    testing::Values(EnergyCase{"stretching", with(&MembraneParams::k_s, 0.9)},
                    EnergyCase{"linear_stretching", with(&MembraneParams::k_slin, 0.5)},
                    EnergyCase{"bending", with(&MembraneParams::k_b, 0.7)},
                    EnergyCase{"volume", with(&MembraneParams::k_v, 0.9)},
                    EnergyCase{"local_area_gradient", gradient_local_area(0.9)},
                    EnergyCase{"paper_rbc_all_energy_terms",
                               MembraneParams{0.009, 0.0, 0.007, 0.0, 0.0, 0.9, 0.0}}),
    [](const auto& info) { return info.param.term; });

}  // namespace
}  // namespace cytosol
