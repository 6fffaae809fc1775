#pragma once
// Mesh files (um, triangles 0-based and counter-clockwise seen from outside):
//   OFF            read and write
//   PyOIF pair     read and write: a nodes file "x y z" per line and a
//                  triangles file "i j k" per line, named as the group's
//                  scripts name them (prefix P: Pnodes.dat, Ptriangles.dat)
//   legacy VTK     write only: POLYDATA for ParaView
// Readers never trust their input: any problem is a MeshFileError naming the
// file and line. Readers check indices, not topology (see check_mesh). Writers
// write whole files or nothing (harness/io/atomic_file.hpp), creating folders.
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "solver/mesh/mesh.hpp"

namespace cytosol::harness {

struct MeshFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Mesh read_off(const std::filesystem::path& file);
void write_off(const std::filesystem::path& file, const Mesh& mesh);

struct PyOifFiles {
  std::filesystem::path nodes, triangles;
};
PyOifFiles pyoif_files(const std::filesystem::path& prefix);
Mesh read_pyoif(const PyOifFiles& files);
void write_pyoif(const PyOifFiles& files, const Mesh& mesh);

void write_vtk(const std::filesystem::path& file, const Mesh& mesh);

// By extension: .off, .vtk (write only); anything else is a PyOIF prefix.
Mesh read_mesh(const std::filesystem::path& file);
// Returns the files written (two for a PyOIF prefix).
std::vector<std::filesystem::path> write_mesh(const std::filesystem::path& file, const Mesh& mesh);

}  // namespace cytosol::harness
