#include "solver/confinement/cell_seeding.hpp"

#include <stdexcept>

#include "solver/confinement/bins.hpp"
#include "solver/confinement/edge_rule.hpp"
#include "solver/confinement/inside_mesh.hpp"
#include "solver/confinement/node_grid.hpp"
#include "solver/confinement/node_repulsion.hpp"
#include "solver/mesh/measures.hpp"

namespace cytosol::confinement {
namespace {

// SplitMix64's step: a fresh, reproducible stream for each redraw of one seed.
std::uint64_t next_stream(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Mesh translated(const Mesh& mesh, const Vec3& shift) {
  Mesh out = mesh;
  for (Vec3& x : out.nodes) x += shift;
  return out;
}

// n points uniform in `box` where `accept` holds: uniform in the box (particles::seed_uniform),
// those rejected drawn again from the next stream. The first draw uses `seed` itself.
template <class Accept>
std::vector<Vec3> seeds_where(const Accept& accept, const Eigen::AlignedBox3d& box, std::size_t n,
                              std::uint64_t seed) {
  const Domain local{box.sizes(), {false, false, false}};
  std::vector<Vec3> out;
  out.reserve(n);
  for (int round = 0; out.size() < n; ++round, seed = next_stream(seed)) {
    if (round == 64)
      throw std::runtime_error("seed_in_cell: the seed box leaves almost no room in the cell");
    for (const Vec3& p : particles::seed_uniform(local, n - out.size(), seed))
      if (accept(p + box.min())) out.push_back(p + box.min());
  }
  return out;
}

// Does the box centred at c with half extents `half` contain no node, and lie in the mesh
// along its twelve edges (sampled every `spacing`)?
bool box_fits(const Mesh& mesh, const InsideTest& test, const Vec3& c, const Vec3& half,
              double spacing) {
  for (const Vec3& x : mesh.nodes)
    if (((x - c).cwiseAbs() - half).maxCoeff() < 0.0) return false;
  for (int k = 0; k < 3; ++k) {  // the four edges along axis k
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const int samples = static_cast<int>(std::ceil(2.0 * half[k] / spacing));
    for (int corner = 0; corner < 4; ++corner)
      for (int s = 0; s <= samples; ++s) {
        Vec3 p = c;
        p[k1] += (corner & 1 ? 1.0 : -1.0) * half[k1];
        p[k2] += (corner & 2 ? 1.0 : -1.0) * half[k2];
        p[k] += half[k] * (2.0 * s / samples - 1.0);
        if (!test.inside(p)) return false;
      }
  }
  return true;
}

}  // namespace

CellSeedParams paper_cell_seeding(double r_h_um) {
  CellSeedParams p{.relax = particles::paper_relaxation(r_h_um),
                   .membrane = inner_confinement(r_h_um),
                   .region = SeedRegion::inscribed_box};
  p.relax.wall.reset();
  return p;
}

Eigen::AlignedBox3d inscribed_box(const Mesh& mesh) {
  const Eigen::AlignedBox3d bounds = node_box(mesh.nodes);
  const Vec3 c = bounds.center();
  const InsideTest test(mesh.nodes, mesh.triangles);
  if (!test.inside(c))
    throw std::invalid_argument(
        "inscribed_box: the centre of the mesh's bounding box is outside it");
  const double spacing = 0.5 * mean_edge_length(mesh);
  Vec3 half = 0.01 * bounds.sizes() / 2.0;
  const auto grow = [&](const Vec3& scale) {
    const Vec3 trial = half.cwiseProduct(scale);
    if (!box_fits(mesh, test, c, trial, spacing)) return false;
    half = trial;
    return true;
  };
  // In the bounding box's shape until it touches, then axis by axis; coarse to fine.
  for (double f : {1.1, 1.01, 1.001})
    while (grow(Vec3::Constant(f))) {
    }
  for (double f : {1.1, 1.01, 1.001})
    for (bool grew = true; grew;) {
      grew = false;
      for (int k = 0; k < 3; ++k) grew |= grow(Vec3::Ones() + (f - 1.0) * Vec3::Unit(k));
    }
  return {c - half, c + half};
}

CellSeeding seed_in_cell(const Mesh& mesh, double phi, const CellSeedParams& params,
                         std::uint64_t seed) {
  require_edge_rule(mesh, params.membrane.c_star_um);
  const Eigen::AlignedBox3d bounds = node_box(mesh.nodes);
  const Mesh cell = translated(mesh, -bounds.min());
  const double r_h = params.relax.r_h_um;
  const std::size_t n = particles::particle_count(phi, area_and_volume(cell).volume_um3, r_h);
  const InsideTest inside(cell.nodes, cell.triangles);
  const double c_star = params.membrane.c_star_um;
  NodeGrid grid;  // the membrane is held: one grid for all seeds
  grid.build(cell.nodes, c_star);
  // Seeds inside the mesh and beyond c* of every node, where F* is zero. Node-based F* pushes
  // a DP within about 0.02 um inside a facet outwards (the facet's far neighbours lie deeper
  // than it), so a seed there would leak.
  const auto clear_inside = [&](const Vec3& p) {
    bool clear = true;
    grid.for_each_candidate(p, [&](std::uint32_t j) {
      clear = clear && (p - cell.nodes[j]).squaredNorm() >= c_star * c_star;
    });
    return clear && inside.inside(p);
  };

  CellSeeding out;
  out.seed_box =
      params.region == SeedRegion::inscribed_box ? inscribed_box(cell) : node_box(cell.nodes);
  out.seeding = {.r_h_um = r_h,
                 .phi = phi,
                 .box = Domain{bounds.sizes(), {false, false, false}},
                 .seed = seed,
                 .c_star_um = c_star,
                 .x = seeds_where(clear_inside, out.seed_box, n, seed)};

  const particles::SoftSphere force = params.membrane.force();
  particles::RelaxParams relax = params.relax;
  relax.wall.reset();
  ContactList near;
  relax.extra_forces = [&](std::span<const Vec3> x, std::span<Vec3> f) {
    near.update(cell.nodes, out.seeding.box, x, c_star);
    add_node_repulsion(force, near, cell.nodes, out.seeding.box, x, f, {}, 0.0);
  };
  out.relax = particles::relax(out.seeding.box, out.seeding.x, relax);
  out.leaks = count_outside(cell.nodes, cell.triangles, out.seeding.x);
  return out;
}

std::vector<Vec3> place_in_cell(const particles::Seeding& seeding, const Mesh& mesh,
                                const Vec3& centre_um) {
  const Vec3 shift = node_box(mesh.nodes).min() - node_centroid(mesh.nodes) + centre_um;
  std::vector<Vec3> out;
  out.reserve(seeding.x.size());
  for (const Vec3& x : seeding.x) out.push_back(x + shift);
  return out;
}

}  // namespace cytosol::confinement
