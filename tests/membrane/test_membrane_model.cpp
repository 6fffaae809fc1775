// What MembraneModel refuses, and the paper's coefficient sets.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "tests/membrane/membrane_test_support.hpp"

namespace cytosol {
namespace {

using namespace testing_support;

std::string construction_error(const Mesh& m, const MembraneParams& p) {
  try {
    MembraneModel model(m, p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(MembraneModel, RefusesAMeshThatIsNotAClosedOutwardSurface) {
  Mesh open = make_sphere(3.0, 42);
  open.triangles.pop_back();
  EXPECT_NE(construction_error(open, paper_sphere_params()).find("one triangle"),
            std::string::npos);
  Mesh inward = make_sphere(3.0, 42);
  for (Triangle& t : inward.triangles) std::swap(t[1], t[2]);
  EXPECT_NE(construction_error(inward, paper_sphere_params()).find("inward"), std::string::npos);
}

TEST(MembraneModel, RefusesNegativeOrNonFiniteCoefficientsByName) {
  MembraneParams p = paper_rbc_params();
  p.k_ag = -1.0;
  EXPECT_NE(construction_error(make_rbc(92), p).find("k_ag"), std::string::npos);
  p = paper_rbc_params();
  p.k_b = std::nan("");
  EXPECT_NE(construction_error(make_rbc(92), p).find("k_b"), std::string::npos);
}

TEST(MembraneModel, RefusesSpansOfTheWrongSize) {
  const MembraneModel model(make_rbc(92), paper_rbc_params());
  std::vector<Vec3> x(92, Vec3::Zero()), f(91, Vec3::Zero());
  EXPECT_THROW(model.add_forces(x, {}, f), std::invalid_argument);
  EXPECT_THROW(model.energy(f), std::invalid_argument);
}

TEST(MembraneModel, KeepsTheRelaxedReference) {
  const Mesh rbc = make_rbc();
  const MembraneModel model(rbc, paper_rbc_params());
  const MembraneReference& ref = model.reference();
  EXPECT_EQ(ref.edges.size(), 3000u);
  EXPECT_EQ(ref.A0_um2.size(), 2000u);
  EXPECT_NEAR(ref.S0_um2, model.diagnostics(rbc.nodes).area_um2, 1e-12);
  EXPECT_NEAR(ref.V0_um3, model.diagnostics(rbc.nodes).volume_um3, 1e-12);
  // The biconcave dimple is concave: some hinges above pi, most below.
  int concave = 0;
  for (double theta : ref.theta0) concave += theta > std::numbers::pi;
  EXPECT_GT(concave, 0);
  EXPECT_LT(concave, 1500);
}

TEST(PaperParams, AreTableA2) {
  constexpr MembraneParams rbc = paper_rbc_params();
  EXPECT_EQ(rbc.k_s, 0.009);
  EXPECT_EQ(rbc.k_b, 0.007);
  EXPECT_EQ(rbc.k_al, 0.09);
  EXPECT_EQ(rbc.k_ag, 0.9);
  EXPECT_EQ(rbc.k_v, 0.9);
  EXPECT_EQ(rbc.k_slin + rbc.k_visc, 0.0);
  constexpr MembraneParams sphere = paper_sphere_params();
  for (double k : {sphere.k_s, sphere.k_b, sphere.k_al, sphere.k_ag, sphere.k_v}) EXPECT_EQ(k, 2.0);
}

}  // namespace
}  // namespace cytosol
