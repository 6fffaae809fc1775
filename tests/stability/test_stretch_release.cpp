// Stretching forces up to 10 times the paper's largest (0.192 nN, Table A6) on an RBC
// filled with DPs, then release. Fluid-free to stay fast: the membrane's own viscosity
// (k_visc) and DPD damp the motion in place of the plasma, and dt is coarse (half the
// scene's bound). Asserted: the run stays bounded or the watchdog stops it with a clear
// message; once released, no triangle is inverted and no DP is outside the membrane.
#include <algorithm>
#include <memory>
#include <numeric>

#include "solver/confinement/cell_seeding.hpp"
#include "solver/confinement/confinement_effect.hpp"
#include "solver/external/point_loads.hpp"
#include "solver/membrane/cell_points.hpp"
#include "solver/membrane/membrane_effect.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/particles/particle_effect.hpp"
#include "tests/stability/stability_support.hpp"

namespace cytosol::stability {
namespace {

constexpr double kPaperForce_nN = 0.192, kR_h = 0.2, kBox_um = 40.0;

struct FilledCell {
  Scene scene;
  MembraneEffect* membrane = nullptr;
  confinement::ConfinementEffect* confinement = nullptr;
  PointLoads* loads = nullptr;
};

// The `count` nodes with the smallest (or largest) x: where the tweezers hold the cell.
std::vector<std::size_t> end_nodes(const std::vector<Vec3>& x, std::size_t count, bool low) {
  std::vector<std::size_t> idx(x.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::partial_sort(idx.begin(), idx.begin() + count, idx.end(), [&](std::size_t a, std::size_t b) {
    return low ? x[a].x() < x[b].x() : x[a].x() > x[b].x();
  });
  idx.resize(count);
  return idx;
}

std::unique_ptr<FilledCell> filled_rbc(double force_nN) {
  auto c = std::make_unique<FilledCell>();
  Scene& s = c->scene;
  s.world.domain.length_um = Vec3::Constant(kBox_um);
  s.world.domain.periodic = {true, true, true};
  const Mesh rbc = make_rbc(1002);
  const Vec3 centre = Vec3::Constant(0.5 * kBox_um);
  const auto seeded =
      confinement::seed_in_cell(rbc, 0.2, confinement::paper_cell_seeding(kR_h), 11);
  s.world.points.push_back(
      resting_points("dps", confinement::place_in_cell(seeded.seeding, rbc, centre)));
  const Vec3 centres[] = {centre};
  s.world.points.push_back(make_cell_points(rbc, centres, "rbc"));
  MembraneParams mp = paper_rbc_params();
  mp.k_visc = 0.5;  // stands in for the plasma's damping
  c->membrane = &s.add(std::make_unique<MembraneEffect>(MembraneModel(rbc, mp), 1, 1));
  s.add(std::make_unique<particles::ParticleEffect>(
      0, particles::paper_particles(kR_h, 10.0, "soft_sphere")));
  c->confinement = &s.add(std::make_unique<confinement::ConfinementEffect>(
      0, 1, rbc, 1, confinement::inner_confinement(kR_h)));
  c->loads = &s.add(std::make_unique<PointLoads>());
  const auto& x = s.world.points[1].x;
  const std::size_t held =
      x.size() / 20;  // 5% of the nodes at each end, as the tweezers' end_fraction
  c->loads->add({1, end_nodes(x, held, true), Vec3(-force_nN, 0, 0)});
  c->loads->add({1, end_nodes(x, held, false), Vec3(force_nN, 0, 0)});
  s.world.dt_us = 0.5 * s.dt_bound().dt_us;
  s.check_time_step();
  return c;
}

double axial_diameter(const std::vector<Vec3>& x) {
  const auto [lo, hi] = std::minmax_element(
      x.begin(), x.end(), [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); });
  return hi->x() - lo->x();
}

class StretchRelease : public ::testing::TestWithParam<double> {};

TEST_P(StretchRelease, NoInvertedTrianglesAndNoDpOutsideAfterRelease) {
  const double force = GetParam() * kPaperForce_nN;
  auto c = filled_rbc(force);
  Scene& s = c->scene;
  const auto& nodes = s.world.points[1].x;
  const double d0 = axial_diameter(nodes);
  const std::int64_t phase = 4000;
  const Outcome pulled = run_guarded(s, phase, 100);
  const double d_pulled = axial_diameter(nodes);
  record("RBC pulled with " + std::to_string(force) + " nN, dt " + std::to_string(s.world.dt_us) +
             " us",
         pulled);
  if (pulled.unstable) {
    expect_clear_message(pulled, pulled.message.substr(0, pulled.message.find(':')), " at step ");
    return;
  }
  c->loads->clear();
  const Outcome released = run_guarded(s, phase, 100);
  record("RBC released from " + std::to_string(force) + " nN", released);
  ASSERT_FALSE(released.unstable) << released.message;
  const MembraneDiagnostics d =
      c->membrane->model().diagnostics(c->membrane->cell_positions(s.world, 0));
  EXPECT_EQ(d.inverted_triangles, 0);
  EXPECT_EQ(c->confinement->leaks(s.world), 0u);
  EXPECT_GT(d_pulled, d0);  // the pull did stretch it
  std::cout << "[hard case]   D axial " << d0 << " -> " << d_pulled << " -> "
            << axial_diameter(nodes) << " um, edge ratio " << d.min_edge_ratio << ".."
            << d.max_edge_ratio << "\n";
}

INSTANTIATE_TEST_SUITE_P(UpToTenTimesThePaper, StretchRelease, ::testing::Values(1.0, 3.0, 10.0));

}  // namespace
}  // namespace cytosol::stability
