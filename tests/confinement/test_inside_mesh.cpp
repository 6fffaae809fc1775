// The leak count's point-in-mesh test: points known inside and outside a sphere and an RBC,
// the fast ray test against the winding number, and rays through nodes and edges.
#include <gtest/gtest.h>

#include <vector>

#include "solver/confinement/inside_mesh.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "tests/confinement/confinement_test_support.hpp"

namespace cytosol::confinement {
namespace {

using namespace testing_support;

TEST(InsideMesh, KnowsInsideAndOutsideOfASphere) {
  const Mesh sphere = make_sphere(3.0, 304);
  const InsideTest test(sphere.nodes, sphere.triangles);
  // Inscribed radius of the faceted sphere is below 3 um: stay 5 % clear of it.
  std::vector<Vec3> inside = in_ball(500, Vec3::Zero(), 2.85, 1);
  std::vector<Vec3> outside;
  for (const Vec3& p : in_ball(2000, Vec3::Zero(), 6.0, 2))
    if (p.norm() > 3.05) outside.push_back(p);
  for (const Vec3& p : inside) ASSERT_TRUE(test.inside(p)) << p.transpose();
  for (const Vec3& p : outside) ASSERT_FALSE(test.inside(p)) << p.transpose();
  EXPECT_EQ(count_outside(sphere.nodes, sphere.triangles, inside), 0u);
  EXPECT_EQ(count_outside(sphere.nodes, sphere.triangles, outside), outside.size());
  EXPECT_NEAR(winding_number(Vec3::Zero(), sphere.nodes, sphere.triangles), 1.0, 1e-12);
  EXPECT_NEAR(winding_number(Vec3(5, 1, 0), sphere.nodes, sphere.triangles), 0.0, 1e-12);
}

TEST(InsideMesh, KnowsTheRbcsDimpleAndRim) {
  const Mesh rbc = make_rbc();  // half-thickness 0.405 um at the centre, about 1.2 um at the torus
  const InsideTest test(rbc.nodes, rbc.triangles);
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(0, 0, 0.3), Vec3(2.6, 0, 1.0), Vec3(0, -2.6, -1.0),
                        Vec3(3.8, 0, 0), Vec3(-2.0, 2.0, 0.5)})
    EXPECT_TRUE(test.inside(p)) << p.transpose();
  // Above the dimple (inside the bounding box), beyond the rim, above the torus.
  for (const Vec3& p : {Vec3(0, 0, 0.6), Vec3(0, 0, -0.6), Vec3(4.0, 0, 0), Vec3(2.8, 2.8, 0),
                        Vec3(2.6, 0, 1.4), Vec3(0.5, 0.5, 1.0)})
    EXPECT_FALSE(test.inside(p)) << p.transpose();
}

TEST(InsideMesh, RayTestAgreesWithTheWindingNumber) {
  for (const Mesh& mesh : {make_sphere(3.0, 304), make_rbc(), make_rbc(92)}) {
    const InsideTest test(mesh.nodes, mesh.triangles);
    for (const Vec3& p : in_ball(1000, Vec3::Zero(), 4.2, 3)) {
      const double w = winding_number(p, mesh.nodes, mesh.triangles);
      ASSERT_TRUE(std::abs(w) < 1e-9 || std::abs(w - 1.0) < 1e-9) << w;
      ASSERT_EQ(test.inside(p), w > 0.5) << p.transpose();
    }
  }
}

TEST(InsideMesh, RaysThroughNodesAndEdgesStayExact) {
  const Mesh rbc = make_rbc();
  const InsideTest test(rbc.nodes, rbc.triangles);
  const auto& x = rbc.nodes;
  // Straight below or above a node, an edge midpoint, each 0.1 um inside the membrane along
  // z: the ray from there runs through that node or edge.
  for (std::size_t t = 0; t < rbc.triangles.size(); t += 10) {
    const Triangle& tri = rbc.triangles[t];
    for (const Vec3& on : {x[tri[0]], Vec3(0.5 * (x[tri[0]] + x[tri[1]]))}) {
      const Vec3 p = on - Vec3(0, 0, on.z() > 0 ? 0.1 : -0.1);
      ASSERT_EQ(test.inside(p), winding_number(p, rbc.nodes, rbc.triangles) > 0.5) << p.transpose();
    }
  }
}

TEST(InsideMesh, ANonFinitePointIsOutside) {
  const Mesh sphere = make_sphere(1.0, 42);
  const std::vector<Vec3> p{Vec3::Constant(std::nan(""))};
  EXPECT_EQ(count_outside(sphere.nodes, sphere.triangles, p), 1u);
}

}  // namespace
}  // namespace cytosol::confinement
