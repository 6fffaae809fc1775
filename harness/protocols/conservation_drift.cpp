// Long-run conservation (issue 8): a membrane sphere coupled to a periodic fluid,
// launched through fluid at rest and left alone for many steps. Nothing enters or
// leaves the box, so the total mass and momentum (fluid plus nodes) must stay
// where they started, and the OIF global area and volume terms hold the cell's
// area and volume at their reference values. Measured: how far each drifted.
#include <algorithm>
#include <cmath>

#include "harness/protocols/cell_setup.hpp"
#include "harness/protocols/fluid_setup.hpp"
#include "harness/protocols/registry.hpp"
#include "harness/sampled_loop.hpp"
#include "solver/coupling/friction_coupling.hpp"
#include "solver/membrane/membrane_params.hpp"
#include "solver/mesh/measures.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {
namespace {

struct Totals {
  double mass_pg, area_um2, volume_um3;
  Vec3 momentum_pg_um_us;
};

Totals totals(const Fluid& fluid, const LatticeUnits& u, const PointSet& nodes, const Mesh& mesh) {
  const double m_node = nodes.mass_pg;
  Totals t{fluid.total_mass() * u.mass_pg(), 0, 0, Vec3::Zero()};
  for (int k = 0; k < 3; ++k)
    t.momentum_pg_um_us[k] = u.mass_pg() * u.velocity_from_lattice(fluid.total_momentum()[k]);
  for (const Vec3& v : nodes.v) t.momentum_pg_um_us += m_node * v;
  t.mass_pg += m_node * static_cast<double>(nodes.size());
  const AreaVolume av = area_and_volume(nodes.x, mesh.triangles);
  t.area_um2 = av.area_um2, t.volume_um3 = av.volume_um3;
  return t;
}

double max_abs(const json& series) {
  double m = 0;
  for (const auto& v : series) m = std::max(m, std::abs(v.get<double>()));
  return m;
}

PointOutcome run(const Params& p, Progress& progress) {
  const double L = p.num("box_um");
  FluidSetup fs = fluid_setup(p, Vec3::Constant(L), {false, false, false});
  Scene scene;
  set_box(scene, fs);
  auto& fluid = add_fluid(scene, fs);
  const Mesh mesh = sphere_mesh(p);
  const Cell cell = add_cell(scene, p, mesh, Vec3::Constant(0.5 * L));
  scene.add(std::make_unique<FrictionCoupling>(fluid, fs.units)).couple(cell.set, cell.gamma);
  PointSet& nodes = scene.world.points[cell.set];
  for (auto& v : nodes.v) v = Vec3(p.num("launch_velocity_mm_s") * 1e-3, 0, 0);

  const Totals t0 = totals(fluid, fs.units, nodes, mesh);
  const double p0 = t0.momentum_pg_um_us.norm();
  json series = {{"step", json::array()},
                 {"mass_rel", json::array()},
                 {"momentum_rel", json::array()},
                 {"area_rel", json::array()},
                 {"volume_rel", json::array()}};
  // Relative to the start for mass and momentum, to the mesh at rest for area and volume.
  auto sample = [&] {
    const Totals t = totals(fluid, fs.units, nodes, mesh);
    series["step"].push_back(scene.world.step);
    series["mass_rel"].push_back((t.mass_pg - t0.mass_pg) / t0.mass_pg);
    series["momentum_rel"].push_back((t.momentum_pg_um_us - t0.momentum_pg_um_us).norm() / p0);
    series["area_rel"].push_back((t.area_um2 - cell.area_um2) / cell.area_um2);
    series["volume_rel"].push_back((t.volume_um3 - cell.volume_um3) / cell.volume_um3);
  };
  const std::int64_t every = p.integer("sample_every");
  SampledLoop loop(scene, progress, "drift", series);
  if (!loop.resumed()) sample();
  loop.run(std::max<std::int64_t>(1, p.integer("steps") / every), every,
           [&](std::int64_t) { sample(); });

  PointOutcome out;
  out.cost.add(scene);
  for (const char* q : {"mass", "momentum", "area", "volume"}) {
    const json& s = series[std::string(q) + "_rel"];
    out.measured[std::string(q) + "_drift_rel"] = max_abs(s);
    out.measured[std::string(q) + "_end_rel"] = s.back();
  }
  out.measured["initial_momentum_pg_um_us"] = p0;
  out.measured["coupling_gamma_pg_us"] = cell.gamma;
  out.series = series;
  return out;
}

}  // namespace

ProtocolSpec conservation_drift_protocol() {
  ProtocolSpec s;
  s.name = "conservation_drift";
  s.doc =
      "Long-run drift (issue 8): a membrane sphere launched through a periodic fluid at rest; "
      "largest drift of total mass and momentum (fluid and nodes) from the start, and of the "
      "cell's area and volume from the mesh at rest.";
  s.parameters =
      concat({fluid_parameters(),
              sphere_parameters(),
              membrane_parameters(paper_sphere_params(), "sphere"),
              {
                  positive("box_um", "um", 10.0, "periodic cube side", 1e3),
                  number("launch_velocity_mm_s", "mm/s", 10.0,
                         "initial velocity of every node along x", -1e4, 1e4),
                  integer("steps", 1000000, "steps to run", 1, 1e10),
                  integer("sample_every", 1000, "steps between samples of the totals", 1, 1e9),
              }});
  s.required_effects = {"fluid", "membrane", "coupling"};
  s.measures = {
      {"mass_drift_rel", "", "largest |M - M0| / M0 over the samples, fluid plus nodes"},
      {"momentum_drift_rel", "", "largest |P - P0| / |P0| over the samples, fluid plus nodes"},
      {"area_drift_rel", "", "largest |A - A_rest| / A_rest of the cell over the samples"},
      {"volume_drift_rel", "", "largest |V - V_rest| / V_rest of the cell over the samples"},
      {"mass_end_rel", "", "(M - M0) / M0 at the end"},
      {"momentum_end_rel", "", "|P - P0| / |P0| at the end"},
      {"area_end_rel", "", "(A - A_rest) / A_rest at the end"},
      {"volume_end_rel", "", "(V - V_rest) / V_rest at the end"},
      {"initial_momentum_pg_um_us", "pg um/us", "|P0|: the launched cell's momentum"},
      {"coupling_gamma_pg_us", "nN s/m", "IB-DC friction per node used"},
  };
  s.run = run;
  return s;
}

}  // namespace cytosol::harness
