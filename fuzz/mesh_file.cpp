// Fuzz target: the mesh readers (harness/io/mesh_io.hpp). The first byte picks the format:
// 'P' a PyOIF pair (nodes file, a NUL byte, triangles file), anything else OFF. Any input
// is a mesh or a MeshFileError naming file and line; a mesh read is then checked for
// topology (check_mesh), which must answer for any indices the reader let through.
#include <typeinfo>

#include "fuzz/fuzz_input.hpp"
#include "harness/io/mesh_io.hpp"
#include "solver/mesh/mesh_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cytosol;
  using namespace cytosol::harness;
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    Mesh m;
    if (data[0] == 'P') {
      const auto cut = bytes.find('\0');
      const std::string prefix = (fuzz::scratch_dir() / "P").string();
      fuzz::write_input("Pnodes.dat", bytes.substr(0, cut));
      fuzz::write_input("Ptriangles.dat",
                        cut == std::string_view::npos ? "" : bytes.substr(cut + 1));
      m = read_mesh(prefix);
    } else {
      m = read_mesh(fuzz::write_input("mesh.off", bytes));
    }
    check_mesh(m);
  } catch (const MeshFileError&) {
  } catch (const std::exception& e) {
    fuzz::finding("read_mesh", e);
  }
  return 0;
}
