// The outer DP-sphere cutoff (outer_c_star_r_h) reaches the dragged sphere's confinement: it
// sets how close the seeded DPs come to the surface, and the sphere's edge rule bounds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "harness/case_file.hpp"
#include "harness/protocols/drag_setup.hpp"
#include "solver/mesh/measures.hpp"

namespace {

using namespace cytosol;
using namespace cytosol::harness;

const std::string kSource = CYTOSOL_SOURCE_DIR;

// The nearest DP centre's distance from the surface of the sphere, seeded in a 12 um box.
double nearest_dp_um(double outer_c_star_r_h) {
  const References refs(kSource + "/reference");
  const Case c = load_case(kSource + "/cases/drag_in_suspension.json", refs);
  const auto points =
      resolve_points(c, "quick", {{"box_um", 12}, {"outer_c_star_r_h", outer_c_star_r_h}});
  const Params p(points.at(0), c.effects);
  Scene scene;
  DraggedSphere d = add_dragged_sphere(scene, p);
  const SphereInSuspension s = add_suspension_around_sphere(scene, d, p);
  const Vec3 centre = node_centroid(scene.world.points[d.sphere.set].x);
  double nearest = std::numeric_limits<double>::infinity();
  for (const Vec3& x : scene.world.points[s.dp_set].x)
    nearest = std::min(nearest, (x - centre).norm() - p.num("sphere_radius_um"));
  return nearest;
}

TEST(DragOuterCutoff, AShorterCutoffLetsTheDpsCloser) {
  EXPECT_LT(nearest_dp_um(1.0), nearest_dp_um(1.25) - 0.05);
}

TEST(DragOuterCutoff, ACutoffBelowTheSpheresTriangleGapsIsRefused) {
  try {
    nearest_dp_um(0.8);
    FAIL() << "c* = 0.4 um on the 304-node sphere was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("c*_soft = 0.4 um is too small"), std::string::npos)
        << e.what();
  }
}

}  // namespace
