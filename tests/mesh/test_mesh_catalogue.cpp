// One property test over every generated mesh (libigl style): closed, manifold,
// oriented outward, Euler characteristic 2, exact node count, 2N - 4 triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "solver/mesh/make_rbc.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "solver/mesh/measures.hpp"
#include "solver/mesh/mesh_check.hpp"

namespace cytosol {
namespace {

struct Generated {
  std::string name;
  int nodes;
  std::function<Mesh()> make;
};

std::ostream& operator<<(std::ostream& os, const Generated& g) { return os << g.name; }

class Catalogue : public testing::TestWithParam<Generated> {};

TEST_P(Catalogue, IsClosedOrientedManifoldOfSphereTopology) {
  const Mesh m = GetParam().make();
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.closed_surface()) << r.problem;
  EXPECT_TRUE(r.closed && r.manifold && r.oriented && r.outward && r.indices_valid);
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_EQ(r.nodes, GetParam().nodes);
  EXPECT_EQ(r.triangles, 2 * GetParam().nodes - 4);
  EXPECT_EQ(r.edges, 3 * GetParam().nodes - 6);
}

const Generated kMeshes[] = {
    {"sphere_12", 12, [] { return make_sphere(1.0, 12); }},
    {"sphere_42_icosphere", 42, [] { return make_sphere(2.0, 42); }},
    {"sphere_100", 100, [] { return make_sphere(3.0, 100); }},
    {"sphere_304_paper", 304, [] { return make_sphere(3.0, 304); }},
    {"sphere_393", 393, [] { return make_sphere(3.0, 393); }},
    {"sphere_1002_icosphere", 1002, [] { return make_sphere(4.0, 1002); }},
    {"sphere_2000", 2000, [] { return make_sphere(3.0, 2000); }},
    {"rbc_1002_paper", 1002, [] { return make_rbc(); }},
    {"rbc_482", 482, [] { return make_rbc(482); }},
    {"rbc_642_icosphere", 642, [] { return make_rbc(642, 8.0); }},
};

INSTANTIATE_TEST_SUITE_P(Generated, Catalogue, testing::ValuesIn(kMeshes),
                         [](const auto& info) { return info.param.name; });

TEST(Sphere, Paper304NodesHasMeanEdgeNear066um) {
  const Mesh m = make_sphere(3.0, 304);
  const double edge = mean_edge_length(m);
  RecordProperty("mean_edge_um", std::to_string(edge));
  EXPECT_NEAR(edge, 0.66, 0.02);  // Section 5.4: 0.66 um
}

TEST(Sphere, AreaAndVolumeApproachTheSphereFromBelow) {
  for (int n : {304, 1002, 2000}) {
    const AreaVolume av = area_and_volume(make_sphere(3.0, n));
    const double area = 4.0 * std::numbers::pi * 9.0, volume = 4.0 / 3.0 * std::numbers::pi * 27.0;
    EXPECT_LT(av.area_um2, area);
    EXPECT_GT(av.area_um2, 0.985 * area) << n;
    EXPECT_LT(av.volume_um3, volume);
    EXPECT_GT(av.volume_um3, 0.975 * volume) << n;
  }
}

TEST(Sphere, NodesLieOnTheSphere) {
  for (const Vec3& x : make_sphere(3.0, 304).nodes) EXPECT_NEAR(x.norm(), 3.0, 1e-12);
}

TEST(Sphere, RejectsImpossibleSizes) {
  EXPECT_THROW(make_sphere(3.0, 11), std::invalid_argument);
  EXPECT_THROW(make_sphere(0.0, 304), std::invalid_argument);
  EXPECT_THROW(make_sphere(std::nan(""), 304), std::invalid_argument);
  EXPECT_THROW(make_rbc(1002, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace cytosol
