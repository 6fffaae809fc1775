// Seeding DPs in a closed mesh (Section 4) and the RBC column of Table 3 (Section 5.3).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/confinement/cell_overlap.hpp"
#include "solver/confinement/inside_mesh.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "solver/mesh/measures.hpp"

namespace cytosol::confinement {
namespace {

const Mesh& sphere() {
  static const Mesh m = make_sphere(2.5, 642);
  return m;
}
const Mesh& rbc() {
  static const Mesh m = make_rbc();
  return m;
}

bool box_inside(const Mesh& mesh, const Eigen::AlignedBox3d& box) {
  const InsideTest test(mesh.nodes, mesh.triangles);
  for (int c = 0; c < 8; ++c)
    if (!test.inside(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)))) return false;
  for (const Vec3& x : mesh.nodes)  // strictly inside
    if ((x - box.min()).minCoeff() > 0.0 && (box.max() - x).minCoeff() > 0.0) return false;
  return true;
}

TEST(CellSeeding, InscribedBoxLiesInTheCell) {
  const Eigen::AlignedBox3d s = inscribed_box(sphere());
  EXPECT_TRUE(box_inside(sphere(), s));
  // A sphere's largest inscribed box is the cube of half edge R / sqrt 3 = 1.443 um.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.sizes()[k] / 2.0, 2.5 / std::sqrt(3.0), 0.06);
  const Eigen::AlignedBox3d r = inscribed_box(rbc());
  EXPECT_TRUE(box_inside(rbc(), r));
  EXPECT_NEAR(r.sizes().z() / 2.0, 0.40, 0.02);  // the dimple's half thickness, 0.405 um
  EXPECT_GT(r.sizes().x(), 5.0);                 // out to where the rim thins to that again
}

TEST(CellSeeding, FillsASphereWithTheTargetCountAndNoLeaks) {
  const double phi = 0.3, r_h = 0.25;
  const CellSeeding s = seed_in_cell(sphere(), phi, paper_cell_seeding(r_h), 5);
  const double volume = area_and_volume(sphere()).volume_um3;
  EXPECT_EQ(s.seeding.x.size(), particles::particle_count(phi, volume, r_h));
  EXPECT_EQ(s.leaks, 0u);
  EXPECT_TRUE(s.relax.converged);
  const particles::Overlap o = particles::measure_overlap(s.seeding.box, s.seeding.x, r_h);
  EXPECT_EQ(o.n_pairs, 0u);
  EXPECT_GE(o.d_min_um, 2.0 * r_h);
}

TEST(CellSeeding, SameSeedSameResult) {
  const CellSeedParams p = paper_cell_seeding(0.25);
  const CellSeeding a = seed_in_cell(sphere(), 0.3, p, 9);
  const CellSeeding b = seed_in_cell(sphere(), 0.3, p, 9);
  EXPECT_EQ(a.seeding.x, b.seeding.x);
  EXPECT_EQ(a.relax.iterations, b.relax.iterations);
  EXPECT_NE(a.seeding.x, seed_in_cell(sphere(), 0.3, p, 10).seeding.x);
}

TEST(CellSeeding, RecordsAFileReadySeedingInTheCellsFrame) {
  const CellSeeding s = seed_in_cell(sphere(), 0.2, paper_cell_seeding(0.25), 3);
  EXPECT_EQ(s.seeding.seed, 3u);
  EXPECT_EQ(s.seeding.phi, 0.2);
  EXPECT_EQ(s.seeding.r_h_um, 0.25);
  // What harness/io/seeding_io.hpp checks on reading: bounded axes, positions in [0, L].
  for (int k = 0; k < 3; ++k) {
    EXPECT_FALSE(s.seeding.box.periodic[k]);
    EXPECT_NEAR(s.seeding.box.length_um[k], 5.0, 0.01);
  }
  for (const Vec3& x : s.seeding.x)
    ASSERT_TRUE((x.array() >= 0.0).all() && (x.array() <= s.seeding.box.length_um.array()).all());
  // Placed into a cell centred as make_cell_points centres it: inside that cell.
  const Vec3 centre(30.0, -4.0, 7.5);
  Mesh placed = sphere();
  const Vec3 centroid = node_centroid(placed.nodes);
  for (Vec3& x : placed.nodes) x += centre - centroid;
  EXPECT_EQ(
      count_outside(placed.nodes, placed.triangles, place_in_cell(s.seeding, sphere(), centre)),
      0u);
}

TEST(CellSeeding, SeedsTheWholeCellWhenAsked) {
  CellSeedParams p = paper_cell_seeding(0.25);
  p.region = SeedRegion::whole_cell;
  const CellSeeding s = seed_in_cell(sphere(), 0.3, p, 5);
  EXPECT_TRUE(s.seed_box.min().isZero(1e-12));  // the bounding box, in the seeding's frame
  EXPECT_EQ(s.seed_box.sizes(), s.seeding.box.length_um);
  EXPECT_EQ(s.leaks, 0u);
  EXPECT_EQ(s.seeding.x.size(),
            seed_in_cell(sphere(), 0.3, paper_cell_seeding(0.25), 5).seeding.x.size());
}

TEST(CellSeeding, RefusesAMeshTheCutoffDoesNotClose) {
  EXPECT_THROW(seed_in_cell(rbc(), 0.3, paper_cell_seeding(0.1), 1), std::invalid_argument);
}

TEST(RbcOverlap, RelaxesBelowJammingWithoutOverlapOrLeaks) {
  const CellOverlap r = overlap_replication(rbc(), 0.3, paper_cell_seeding(0.2), 1);
  EXPECT_EQ(r.cell.seeding.x.size(), 835u);  // 0.3 * 93.29 um^3 / (4/3 pi 0.2^3)
  EXPECT_EQ(r.cell.leaks, 0u);
  EXPECT_TRUE(r.cell.relax.converged);
  EXPECT_EQ(r.overlap.n_pairs, 0u);
  EXPECT_GE(r.overlap.d_min_um, 0.4);  // Table 3's no-overlap value
}

}  // namespace
}  // namespace cytosol::confinement
