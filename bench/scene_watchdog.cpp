// The watchdog's cost against a step (issue 8: under 2%): the tweezers' scene at the paper's
// resolution, an RBC (1002 nodes, Table A2) coupled to a periodic 32^3 fluid, with a cell of
// DPs (phi 0.3, r_h 0.2 um) held in by the confinement. BM_Step is one step, BM_CheckHealth
// one watchdog pass; the scene checks every Scene::watch_every (100) steps, so the watchdog
// costs CheckHealth / (100 Step) of the run.
#include <benchmark/benchmark.h>

#include <memory>

#include "solver/confinement/cell_seeding.hpp"
#include "solver/confinement/confinement_effect.hpp"
#include "solver/coupling/friction_coupling.hpp"
#include "solver/fluid/fluid_effect.hpp"
#include "solver/membrane/cell_points.hpp"
#include "solver/membrane/membrane_effect.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/particles/particle_effect.hpp"
#include "solver/scene/scene.hpp"

namespace {

using namespace cytosol;

constexpr int kSide = 32;
constexpr double kR_h = 0.2;

std::unique_ptr<Scene> rbc_scene() {
  auto s = std::make_unique<Scene>();
  s->world.dt_us = 0.05;
  s->world.domain.length_um = Vec3::Constant(kSide);
  FluidParams p;
  p.n = {kSide, kSide, kSide};
  auto& fluid = s->add(std::make_unique<FluidEffect>(make_fluid(p))).fluid();
  const Mesh rbc = make_rbc();
  const Vec3 centre = Vec3::Constant(0.5 * kSide);
  const auto seeded = confinement::seed_in_cell(rbc, 0.3, confinement::paper_cell_seeding(kR_h), 1);
  PointSet dps;
  dps.name = "dps";
  dps.x = confinement::place_in_cell(seeded.seeding, rbc, centre);
  dps.v.assign(dps.x.size(), Vec3::Zero());
  dps.f.assign(dps.x.size(), Vec3::Zero());
  s->world.points.push_back(std::move(dps));
  const Vec3 centres[] = {centre};
  s->world.points.push_back(make_cell_points(rbc, centres, "rbc"));
  s->add(std::make_unique<MembraneEffect>(MembraneModel(rbc, paper_rbc_params()), 1, 1));
  s->add(std::make_unique<particles::ParticleEffect>(
      0, particles::paper_particles(kR_h, 10.0, "soft_sphere")));
  s->add(std::make_unique<confinement::ConfinementEffect>(0, 1, rbc, 1,
                                                          confinement::inner_confinement(kR_h)));
  auto& coupling = s->add(std::make_unique<FrictionCoupling>(fluid, LatticeUnits(1.0, 0.05, 1.0)));
  coupling.couple(0, 1.0);
  coupling.couple(1, 1.0);
  s->check_time_step();
  s->run(20);  // past the first neighbour-list builds
  return s;
}

void BM_Step(benchmark::State& state) {
  auto s = rbc_scene();
  for (auto _ : state) s->step();
}

void BM_CheckHealth(benchmark::State& state) {
  auto s = rbc_scene();
  for (auto _ : state) s->check_health();
}

BENCHMARK(BM_Step)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CheckHealth)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
