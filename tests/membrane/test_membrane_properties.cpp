// One property test over every OIF term on every small mesh: the relaxed mesh
// feels nothing; forces sum to zero force and torque; they are invariant under
// translation and rotate with the mesh.
#include <gtest/gtest.h>

#include "tests/membrane/membrane_test_support.hpp"

namespace cytosol {
namespace {

using namespace testing_support;

struct Case {
  Term term;
  NamedMesh mesh;
};

std::vector<Case> all_cases() {
  std::vector<Case> out;
  for (const Term& t : each_term())
    for (const NamedMesh& m : small_meshes()) out.push_back({t, m});
  return out;
}

class EveryTerm : public testing::TestWithParam<Case> {
 protected:
  MembraneModel model{GetParam().mesh.mesh, GetParam().term.params};
  std::vector<Vec3> x = perturbed(GetParam().mesh.mesh.nodes, 0.1, 11);
  std::vector<Vec3> v = random_vectors(x.size(), 1.0, 12);
};

TEST_P(EveryTerm, RelaxedMeshFeelsNoForce) {
  const auto& x0 = GetParam().mesh.mesh.nodes;
  EXPECT_LT(max_norm(forces(model, x0, std::vector<Vec3>(x0.size(), Vec3::Zero()))), 1e-12);
  // Rigid motion of the relaxed mesh: viscosity must vanish too.
  const Vec3 omega(0.3, -0.2, 0.5), u(1, 2, 3);
  std::vector<Vec3> rigid;
  for (const Vec3& p : x0) rigid.push_back(u + omega.cross(p));
  EXPECT_LT(max_norm(forces(model, x0, rigid)), 1e-12);
}

TEST_P(EveryTerm, SumsToZeroForceAndTorque) {
  const auto f = forces(model, x, v);
  const double scale = max_norm(f);
  ASSERT_GT(scale, 1e-6);
  EXPECT_LT(net_force(f).norm(), 1e-12 * scale * f.size());
  EXPECT_LT(net_torque(x, f).norm(), 1e-12 * scale * f.size());
}

TEST_P(EveryTerm, IsInvariantUnderTranslationAndRotatesWithTheMesh) {
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, -1).normalized()).toRotationMatrix();
  const Vec3 shift(40.0, -25.0, 12.5);
  std::vector<Vec3> xm, vm;
  for (std::size_t i = 0; i < x.size(); ++i) {
    xm.push_back(R * x[i] + shift);
    vm.push_back(R * v[i]);
  }
  const auto f = forces(model, x, v);
  const auto fm = forces(model, xm, vm);
  const double scale = max_norm(f);
  for (std::size_t i = 0; i < f.size(); ++i) ASSERT_LT((fm[i] - R * f[i]).norm(), 1e-10 * scale);
}

INSTANTIATE_TEST_SUITE_P(Oif, EveryTerm, testing::ValuesIn(all_cases()), [](const auto& info) {
  return info.param.term.name + "_" + info.param.mesh.name;
});

}  // namespace
}  // namespace cytosol
