// The membrane's forces come from one pass over the edges (stretching, bending, viscosity) and
// one over the triangles (local area, global area, volume), sharing the triangles' normals:
// all terms together equal the sum of each term alone, and bending from the shared normals
// equals each hinge's own gradient.
#include <gtest/gtest.h>

#include "solver/mesh/dihedral_angle.hpp"
#include "tests/membrane/membrane_test_support.hpp"

namespace cytosol {
namespace {

using namespace testing_support;

double max_difference(std::span<const Vec3> a, std::span<const Vec3> b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).norm());
  return m;
}

TEST(FusedMembraneForces, AllTermsAreTheSumOfEachTermAlone) {
  for (const LocalAreaForm form :
       {LocalAreaForm::oif, LocalAreaForm::gradient, LocalAreaForm::hybrid}) {
    std::vector<NamedMesh> meshes = small_meshes();
    meshes.push_back({"rbc_1002", make_rbc()});
    for (const NamedMesh& m : meshes) {
      MembraneParams all = paper_rbc_params();
      all.k_slin = 0.003;
      all.k_visc = 0.02;
      all.local_area = form;
      const std::vector<Vec3> x = perturbed(m.mesh.nodes, 0.05, 11);
      const std::vector<Vec3> v = random_vectors(x.size(), 1.0, 12);
      const std::vector<Vec3> together = forces(MembraneModel(m.mesh, all), x, v);
      std::vector<Vec3> summed(x.size(), Vec3::Zero());
      for (double MembraneParams::*k :
           {&MembraneParams::k_s, &MembraneParams::k_slin, &MembraneParams::k_b,
            &MembraneParams::k_al, &MembraneParams::k_ag, &MembraneParams::k_v,
            &MembraneParams::k_visc}) {
        MembraneParams one;
        one.local_area = form;
        one.*k = all.*k;
        MembraneModel(m.mesh, one).add_forces(x, v, summed);
      }
      EXPECT_LT(max_difference(together, summed), 1e-12 * max_norm(together)) << m.name;
    }
  }
}

TEST(FusedMembraneForces, BendingFromSharedNormalsIsEachHingesOwnGradient) {
  const Mesh rbc = make_rbc();
  MembraneParams p;
  p.k_b = 0.007;
  const MembraneModel model(rbc, p);
  const std::vector<Vec3> x = perturbed(rbc.nodes, 0.05, 5);
  std::vector<Vec3> direct(x.size(), Vec3::Zero());
  const MembraneReference& ref = model.reference();
  for (std::size_t i = 0; i < ref.edges.size(); ++i) {
    const EdgeWings& e = ref.edges[i];
    const DihedralGradient g = dihedral_angle_gradient(x[e.a], x[e.b], x[e.c], x[e.d]);
    const double k = -p.k_b * (g.theta - ref.theta0[i]);
    const int node[4] = {e.a, e.b, e.c, e.d};
    for (int j = 0; j < 4; ++j) direct[node[j]] += k * g.d_theta[j];
  }
  const std::vector<Vec3> shared = forces(model, x, {});
  EXPECT_LT(max_difference(shared, direct), 1e-12 * max_norm(direct));
}

}  // namespace
}  // namespace cytosol
