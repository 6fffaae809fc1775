#pragma once
// What this machine does per second, measured (bench/rates.json says where each number comes
// from), and what a point's state costs in memory: the plan's only inputs besides the cases.
#include <string>

namespace cytosol::harness {

struct Rates {
  double fluid_mlups = 0;            // D3Q19 node updates, millions per second
  double membrane_node_steps_s = 0;  // membrane forces, IB-DC coupling and integration, per node
  double particle_steps_s = 0;       // DP pairs, confinement, DP-fluid friction, per DP
  double relaxed_particle_seedings_s = 0;   // phi_overlap: a seeding relaxed in a box, per DP
  double confined_particle_seedings_s = 0;  // phi_overlap: a seeding relaxed in the RBC, per DP
  double fluid_bytes_per_node_f64 = 0, fluid_bytes_per_node_f32 = 0;
  double membrane_bytes_per_node = 0, particle_bytes = 0, process_bytes = 0;
};

// Reads `path` (bench/rates.json); throws CaseError naming the file and the key.
Rates load_rates(const std::string& path);

}  // namespace cytosol::harness
