#include "harness/protocols/cell_setup.hpp"

#include "harness/io/mesh_io.hpp"
#include "solver/coupling/friction_rules.hpp"
#include "solver/membrane/cell_points.hpp"
#include "solver/membrane/membrane_effect.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "solver/mesh/measures.hpp"

namespace cytosol::harness {

std::vector<KeySpec> membrane_parameters(const MembraneParams& d, const std::string& column) {
  const std::string from = " (Table A2, " + column + ")";
  return {
      number("k_s", "nN/um", d.k_s, "stretching" + from, 0, 1e6),
      number("k_b", "nN um", d.k_b, "bending" + from, 0, 1e6),
      number("k_al", "nN/um", d.k_al, "local area" + from, 0, 1e6),
      number("k_ag", "nN/um", d.k_ag, "global area" + from, 0, 1e6),
      number("k_v", "nN/um^2", d.k_v, "volume" + from, 0, 1e6),
      number("k_visc", "nN us/um", 0.0, "membrane viscosity on each edge (beyond the paper)", 0,
             1e6),
      choice("local_area", {"oif", "gradient", "hybrid"}, "oif",
             "local-area force: oif, ESPResSo's centroid form (the paper's); gradient, -grad of "
             "(k_al / 4)(A - A0)^2 / A0, Fedosov's local-area energy, equal to oif near rest; "
             "hybrid, oif on dilated triangles and gradient on compressed ones (both beyond the "
             "paper; solver/membrane/membrane_params.hpp)"),
      positive("node_mass_pg", "pg", 1.0, "mass of each mesh node", 1e6),
      number(
          "strain_limit", "", 3.0,
          "watchdog, no physics: the run stops once an edge is stretched beyond this ratio of its "
          "relaxed length or compressed below its inverse",
          1.0, 1e3),
      choice("coupling_rule", {"busik2018", "fixed"}, "busik2018",
             "IB-DC friction: the group's rule for meshes, or coupling_pg_us"),
      positive("coupling_pg_us", "nN s/m", 1.0, "IB-DC friction per node when the rule is fixed",
               1e6),
  };
}

namespace {

KeySpec mesh_file_key(const std::string& nodes_key) {
  return text("mesh_file", "",
              "read the mesh from this file (.off, or a PyOIF prefix P for Pnodes.dat and "
              "Ptriangles.dat; a relative path from the working directory) in place of the "
              "generator, so that another code can run the very same nodes and triangles; its "
              "node count must be " +
                  nodes_key);
}

// The mesh_file's mesh where one is named (its node count checked against `nodes_key`), else
// the generator's.
template <class Generate>
Mesh mesh_of(const Params& p, const std::string& nodes_key, Generate generate) {
  const std::string file = p.str("mesh_file");
  if (file.empty()) return generate();
  Mesh mesh;
  try {
    mesh = read_mesh(file);
  } catch (const MeshFileError& e) {
    throw BadInput(std::string("mesh_file: ") + e.what());
  }
  if (static_cast<int>(mesh.nodes.size()) != p.integer(nodes_key))
    throw BadInput("mesh_file: " + file + " has " + std::to_string(mesh.nodes.size()) +
                   " nodes, expected " + nodes_key + " = " + std::to_string(p.integer(nodes_key)));
  return mesh;
}

}  // namespace

std::vector<KeySpec> sphere_parameters() {
  return {
      positive("sphere_radius_um", "um", 3.0, "sphere radius R (Section 5.2.2: 3 um)", 1e3),
      integer("sphere_nodes", 304, "mesh nodes (Table A2: 304, mean edge 0.66 um at R = 3)", 12,
              1e7),
      mesh_file_key("sphere_nodes"),
  };
}

Mesh sphere_mesh(const Params& p) {
  return mesh_of(p, "sphere_nodes",
                 [&] { return make_sphere(p.num("sphere_radius_um"), p.integer("sphere_nodes")); });
}

std::vector<KeySpec> rbc_parameters() {
  return {
      integer("rbc_nodes", 1002, "mesh nodes (Table A2: 1002, mean edge 0.4 um)", 12, 1e7),
      positive("rbc_diameter_um", "um", 7.82, "Evans-Fung diameter (Section 6: 7.82 um)", 1e3),
      mesh_file_key("rbc_nodes"),
  };
}

Mesh rbc_mesh(const Params& p) {
  return mesh_of(p, "rbc_nodes",
                 [&] { return make_rbc(p.integer("rbc_nodes"), p.num("rbc_diameter_um")); });
}

Cell add_cell(Scene& scene, const Params& p, const Mesh& mesh, const Vec3& centre_um) {
  MembraneParams mp;
  mp.k_s = p.num("k_s");
  mp.k_b = p.num("k_b");
  mp.k_al = p.num("k_al");
  mp.k_ag = p.num("k_ag");
  mp.k_v = p.num("k_v");
  mp.k_visc = p.num("k_visc");
  const std::string form = p.str("local_area");
  mp.local_area = form == "gradient" ? LocalAreaForm::gradient
                  : form == "hybrid" ? LocalAreaForm::hybrid
                                     : LocalAreaForm::oif;
  Cell c;
  c.set = scene.world.points.size();
  c.nodes = mesh.nodes.size();
  const Vec3 centres[] = {centre_um};
  scene.world.points.push_back(make_cell_points(mesh, centres, "cell", p.num("node_mass_pg")));
  scene.add(std::make_unique<MembraneEffect>(MembraneModel(mesh, mp), c.set, 1)).strain_limit =
      p.num("strain_limit");
  const AreaVolume av = area_and_volume(mesh);
  c.area_um2 = av.area_um2;
  c.volume_um3 = av.volume_um3;
  c.mean_edge_um = mean_edge_length(mesh);
  const double rho = p.num("density_pg_um3"), nu = p.num("viscosity_mPas") / rho;
  c.gamma_rule = busik2018_gamma(static_cast<int>(mesh.nodes.size()), c.area_um2, nu, rho);
  c.gamma = p.str("coupling_rule") == "busik2018" ? c.gamma_rule : p.num("coupling_pg_us");
  return c;
}

}  // namespace cytosol::harness
