#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "harness/measure/boundary_correction.hpp"
#include "harness/protocols/registry.hpp"

using namespace cytosol::harness;

TEST(StokesLaw, PaperSphereVelocityAndItsInverse) {
  // Section 5.2.2: 0.4 nN on R = 3 um in 1.2 mPa s gives 5.894 mm/s (5.8946, cut to 4 digits).
  const double v = stokes_velocity_um_us(0.4, 1.2, 3.0);
  EXPECT_NEAR(v * 1e3, 5.894, 1e-3);
  EXPECT_DOUBLE_EQ(stokes_viscosity_mPas(0.4, 3.0, v), 1.2);
}

TEST(BoundaryCorrection, RecoversBothCoefficientsOfASeries) {
  const double a = 3.1, b = 12.0;
  std::vector<double> x = {0.0075, 0.015, 0.03, 0.06, 0.1}, r;
  for (double xi : x) r.push_back(1.0 - a * xi + b * xi * xi * xi);
  const auto c = fit_boundary_correction(x, r);
  EXPECT_EQ(c.points, 5);
  EXPECT_NEAR(c.a, a, 1e-10);
  EXPECT_NEAR(c.b, b, 1e-7);
  EXPECT_NEAR(velocity_ratio(c, 0.04), 1.0 - a * 0.04 + b * 0.04 * 0.04 * 0.04, 1e-12);
}

TEST(BoundaryCorrection, OnePointFitsTheFirstReflectionAloneAndIsExactThere) {
  // The paper's Table 2 at L = 50: -22.02 %.
  const auto c = fit_boundary_correction({0.06}, {1.0 - 0.2202});
  EXPECT_EQ(c.points, 1);
  EXPECT_DOUBLE_EQ(c.b, 0.0);
  EXPECT_NEAR(c.a, 0.2202 / 0.06, 1e-12);
  EXPECT_NEAR(corrected_velocity(c, 4.59, 0.06), 4.59 / 0.7798, 1e-12);
  // Repeated points at one R/L are still one distinct x: a alone, from their mean.
  const auto twice = fit_boundary_correction({0.06, 0.06}, {0.78, 0.76});
  EXPECT_DOUBLE_EQ(twice.b, 0.0);
  EXPECT_NEAR(twice.a, 0.23 / 0.06, 1e-12);
}

TEST(BoundaryCorrection, LeastSquaresOnNoisyPointsBeatsAnyNeighbour) {
  const std::vector<double> x = {0.0075, 0.015, 0.03, 0.06}, r = {0.9839, 0.9556, 0.8905, 0.7798};
  const auto c = fit_boundary_correction(x, r);
  const auto sse = [&](double a, double b) {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double e = r[i] - velocity_ratio({a, b, 0}, x[i]);
      s += e * e;
    }
    return s;
  };
  for (double da : {-1e-3, 1e-3}) EXPECT_LT(sse(c.a, c.b), sse(c.a + da, c.b));
  for (double db : {-1e-1, 1e-1}) EXPECT_LT(sse(c.a, c.b), sse(c.a, c.b + db));
}

TEST(BoundaryCorrection, BadInputNamesWhatIsWrong) {
  EXPECT_THROW(fit_boundary_correction({}, {}), std::invalid_argument);
  EXPECT_THROW(fit_boundary_correction({0.06}, {0.8, 0.9}), std::invalid_argument);
  try {
    fit_boundary_correction({0.06, 0.6}, {0.8, 0.1});
    FAIL() << "R/L = 0.6 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pair 1"), std::string::npos) << e.what();
  }
  const auto c = fit_boundary_correction({0.06}, {0.8});
  EXPECT_THROW(corrected_velocity(c, 1.0, 0.4), std::invalid_argument);  // 1 - a x < 0 there
}

TEST(BoundaryCorrection, TheDragSweepSummaryFitsEveryPointOfTheResult) {
  // What the runner hands drag_sphere's summarize: the result's points, radii mixed.
  const double a = 2.9, b = 8.0;
  cytosol::harness::json points = cytosol::harness::json::array();
  for (double x : {0.0075, 0.015, 0.02, 0.06}) {
    const double r = 1.0 - a * x + b * x * x * x;
    points.push_back({{"parameters", {{"box_um", 3.0 / x}}},
                      {"measured", {{"R_over_L", x}, {"velocity_ratio", r}}}});
  }
  const auto* drag = find_protocol("drag_sphere");
  ASSERT_NE(drag, nullptr);
  ASSERT_TRUE(drag->summarize);
  const auto summary = drag->summarize(points);
  const auto fit = summary.at("boundary_correction");
  EXPECT_EQ(summary.at("first_reflection").at("points").get<int>(), 4);
  EXPECT_EQ(fit.at("points").get<int>(), 4);
  EXPECT_NEAR(fit.at("a").get<double>(), a, 1e-9);
  EXPECT_NEAR(fit.at("b").get<double>(), b, 1e-6);
  EXPECT_DOUBLE_EQ(fit.at("R_over_L_min").get<double>(), 0.0075);
}

TEST(BoundaryCorrection, TheDragSweepSummaryFitsTheFinestResolutionAndEachRadius) {
  // Reference points (grid 1, dt 0.05) of two radii with their own s = R / R_h, and coarse-grid
  // points whose ratios are 10% low: Figure 4's fit must see only the reference.
  const double a = 3.6;
  cytosol::harness::json points = cytosol::harness::json::array();
  auto add = [&](double grid, double R, double s, double x) {
    points.push_back({{"parameters", {{"grid_um", grid}, {"dt_us", 0.05}, {"sphere_radius_um", R}}},
                      {"measured", {{"R_over_L", x}, {"velocity_ratio", s * (1.0 - a * x)}}}});
  };
  for (double x : {0.03, 0.06})
    add(1.0, 3.0, 1.05, x), add(1.0, 2.0, 1.0, 0.5 * x), add(2.0, 3.0, 0.95, x);
  const auto summary = find_protocol("drag_sphere")->summarize(points);
  EXPECT_EQ(summary.at("boundary_correction").at("points").get<int>(), 4);
  EXPECT_DOUBLE_EQ(summary.at("resolution").at("grid_um").get<double>(), 1.0);
  ASSERT_EQ(summary.at("by_resolution").size(), 2u);
  EXPECT_EQ(summary.at("by_resolution")[1].at("boundary_correction").at("points").get<int>(), 2);
  const auto& radii = summary.at("by_radius");
  ASSERT_EQ(radii.size(), 2u);
  for (const auto& r : radii) {
    const double expected_s = r.at("sphere_radius_um").get<double>() == 3.0 ? 1.05 : 1.0;
    EXPECT_NEAR(r.at("s").get<double>(), expected_s, 1e-10);
    EXPECT_NEAR(r.at("a").get<double>(), a, 1e-9);
  }
  EXPECT_TRUE(find_protocol("drag_sphere")->summarize(cytosol::harness::json::array()).is_null());
}

TEST(BoundaryCorrection, TheDragSweepSummaryFitsEachFrictionApartAndKeepsTheRulesLine) {
  // The rule's points (two radii, each with its own friction per node) and a fixed friction
  // whose sphere is 5% slower: Figure 4's line is the rule's, the fixed set is its own entry.
  const double a = 3.6;
  cytosol::harness::json points = cytosol::harness::json::array();
  auto add = [&](const char* rule, double gamma, double s, double x) {
    points.push_back(
        {{"parameters",
          {{"grid_um", 1.0}, {"dt_us", 0.05}, {"coupling_rule", rule}, {"coupling_pg_us", gamma}}},
         {"measured", {{"R_over_L", x}, {"velocity_ratio", s * (1.0 - a * x)}}}});
  };
  for (double x : {0.03, 0.06}) add("busik2018", 1.0, 1.0, x), add("busik2018", 1.0, 1.0, 0.5 * x);
  for (double x : {0.03, 0.06}) add("fixed", 2.0, 0.95, x);
  const auto summary = find_protocol("drag_sphere")->summarize(points);
  EXPECT_EQ(summary.at("boundary_correction").at("points").get<int>(), 4);
  EXPECT_NEAR(summary.at("first_reflection").at("s").get<double>(), 1.0, 1e-10);
  EXPECT_EQ(summary.at("resolution").at("coupling_rule").get<std::string>(), "busik2018");
  const auto& sets = summary.at("by_resolution");
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[1].at("coupling_rule").get<std::string>(), "fixed");
  EXPECT_DOUBLE_EQ(sets[1].at("coupling_pg_us").get<double>(), 2.0);
  EXPECT_NEAR(sets[1].at("first_reflection").at("s").get<double>(), 0.95, 1e-10);
}

TEST(BoundaryCorrection, FirstReflectionSeparatesTheHydrodynamicRadiusFromTheWalls) {
  // A sphere 5% faster than Stokes' with radius R (R_h = R / 1.05) behind walls of a = 3.6.
  const double s = 1.05, a = 3.6;
  std::vector<double> x = {0.015, 0.03, 0.06}, r;
  for (double xi : x) r.push_back(s * (1.0 - a * xi));
  const auto f = fit_first_reflection(x, r);
  EXPECT_NEAR(f.s, s, 1e-12);
  EXPECT_NEAR(f.a, a, 1e-10);
  EXPECT_EQ(f.points, 3);
  EXPECT_THROW(fit_first_reflection({0.03, 0.03}, {0.9, 0.9}), std::invalid_argument);
  EXPECT_THROW(fit_first_reflection({0.03, 0.7}, {0.9, 0.5}), std::invalid_argument);
}
