#pragma once
// The work one point of a protocol does, counted from its parameters before it runs: the lattice
// nodes, membrane nodes and particles it steps, and for how many steps. The plan turns it into
// seconds with the machine's measured rates (harness/plan/rates.hpp).
#include <cstdint>
#include <string>

#include "harness/protocol.hpp"

namespace cytosol::harness {

// One stage of a point: `nodes`, `membrane_nodes` and `particles` stepped together for between
// steps_min (the run stops as early as its criterion allows) and steps_max (its cap) steps.
struct Stage {
  double fluid_nodes = 0, membrane_nodes = 0, particles = 0;
  double steps_min = 0, steps_max = 0;
};

struct PointWork {
  std::vector<Stage> stages;
  // Particle relaxations without fluid (phi_overlap's seedings): particles x seedings, in a
  // box or confined to a cell.
  double relaxed_particles = 0, seedings = 0;
  bool in_cell = false;
  double fluid_nodes_max = 0;  // the largest lattice the point allocates, for its memory
  bool f32 = false;            // populations stored in single precision
};

// Throws CaseError for a protocol the plan does not model.
PointWork point_work(const std::string& protocol, const Params& p);

}  // namespace cytosol::harness
