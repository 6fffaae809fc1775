#pragma once
// `cytosol mesh sphere|rbc [--nodes N] [--radius R_um] --out FILE`: generate a
// mesh, write it (format from the extension: .off, .vtk, else a PyOIF prefix)
// and print its statistics.
#include <iosfwd>
#include <string>
#include <vector>

namespace cytosol::harness {

// args are those after "mesh". Returns 0 on success, 2 on bad usage, 1 when
// the file cannot be written.
int mesh_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace cytosol::harness
