// check_mesh and edge_wings must catch every way a triangle list fails to be a
// closed oriented surface, and the convex hull must close any point cloud.
#include <gtest/gtest.h>

#include <algorithm>

#include "solver/mesh/convex_hull.hpp"
#include "solver/mesh/edges.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "solver/mesh/mesh_check.hpp"

namespace cytosol {
namespace {

Mesh tetrahedron() {
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
          {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

TEST(MeshCheck, AcceptsATetrahedron) {
  const MeshReport r = check_mesh(tetrahedron());
  EXPECT_TRUE(r.closed_surface()) << r.problem;
  EXPECT_EQ(r.edges, 6);
}

TEST(MeshCheck, FindsAnOpenSurface) {
  Mesh m = make_sphere(1.0, 42);
  m.triangles.pop_back();
  const MeshReport r = check_mesh(m);
  EXPECT_FALSE(r.closed);
  EXPECT_NE(r.problem.find("one triangle"), std::string::npos) << r.problem;
}

TEST(MeshCheck, FindsAFlippedTriangle) {
  Mesh m = make_sphere(1.0, 42);
  std::swap(m.triangles[5][0], m.triangles[5][1]);
  const MeshReport r = check_mesh(m);
  EXPECT_FALSE(r.oriented);
  EXPECT_NE(r.problem.find("orientation"), std::string::npos) << r.problem;
}

TEST(MeshCheck, FindsInwardNormals) {
  Mesh m = tetrahedron();
  for (Triangle& t : m.triangles) std::swap(t[1], t[2]);
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.oriented && r.closed);
  EXPECT_FALSE(r.outward);
  EXPECT_FALSE(r.closed_surface());
}

TEST(MeshCheck, FindsTwoSurfacesSharingANode) {
  Mesh m = tetrahedron();
  const Mesh t = tetrahedron();
  for (int i = 1; i < 4; ++i) m.nodes.push_back(t.nodes[i] - Vec3(2, 2, 2));
  // Second tetrahedron reuses node 0: the link of node 0 has two fans.
  auto map = [](int i) { return i == 0 ? 0 : i + 3; };
  for (const Triangle& tri : t.triangles)
    m.triangles.push_back({map(tri[0]), map(tri[1]), map(tri[2])});
  const MeshReport r = check_mesh(m);
  EXPECT_FALSE(r.manifold);
  EXPECT_NE(r.problem.find("fan"), std::string::npos) << r.problem;
}

TEST(MeshCheck, FindsAnEdgeWithThreeTriangles) {
  Mesh m = tetrahedron();
  m.nodes.push_back({1, 1, 1});
  m.triangles.push_back({1, 2, 4});
  EXPECT_FALSE(check_mesh(m).manifold);
}

TEST(MeshCheck, FindsBadIndicesAndUnusedNodes) {
  Mesh m = tetrahedron();
  m.triangles[0][1] = 9;
  EXPECT_NE(check_mesh(m).problem.find("outside"), std::string::npos);
  m = tetrahedron();
  m.triangles[0][1] = m.triangles[0][0];
  EXPECT_NE(check_mesh(m).problem.find("repeats"), std::string::npos);
  m = tetrahedron();
  m.nodes.push_back({5, 5, 5});
  EXPECT_NE(check_mesh(m).problem.find("no triangle"), std::string::npos);
  EXPECT_FALSE(check_mesh(Mesh{}).closed_surface());
}

TEST(EdgeWings, GivesEachEdgeOnceWithWingsOfBothTriangles) {
  const Mesh m = make_sphere(1.0, 100);
  const auto wings = edge_wings(m.triangles);
  ASSERT_EQ(wings.size(), unique_edges(m.triangles).size());
  for (const EdgeWings& e : wings) {
    const Triangle& t1 = m.triangles[e.t_abc];
    const Triangle& t2 = m.triangles[e.t_dcb];
    // (a, b, c) and (d, c, b) are cyclic rotations of the stored triangles.
    auto same_cycle = [](const Triangle& t, int p, int q, int r) {
      for (int k = 0; k < 3; ++k)
        if (t[k] == p && t[(k + 1) % 3] == q && t[(k + 2) % 3] == r) return true;
      return false;
    };
    EXPECT_TRUE(same_cycle(t1, e.a, e.b, e.c));
    EXPECT_TRUE(same_cycle(t2, e.d, e.c, e.b));
  }
}

TEST(EdgeWings, RefusesAnOpenSurface) {
  Mesh m = tetrahedron();
  m.triangles.pop_back();
  EXPECT_THROW(edge_wings(m.triangles), std::invalid_argument);
}

TEST(ConvexHull, ClosesACubeAndSkipsItsCentre) {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i) p.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  p.emplace_back(0.5, 0.5, 0.5);
  const Mesh m{{p.begin(), p.end() - 1}, convex_hull(p)};
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_TRUE(check_mesh(m).closed_surface()) << check_mesh(m).problem;
}

TEST(ConvexHull, RefusesCoplanarPoints) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 3, 0}};
  EXPECT_THROW(convex_hull(p), std::invalid_argument);
}

}  // namespace
}  // namespace cytosol
