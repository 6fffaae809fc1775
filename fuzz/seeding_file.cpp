// Fuzz target: the DP seeding reader (harness/io/seeding_io.hpp). Any input is a seeding
// or a SeedingFileError naming the file and line.
#include <typeinfo>

#include "fuzz/fuzz_input.hpp"
#include "harness/io/seeding_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cytosol::harness;
  const std::string path =
      cytosol::fuzz::write_input("seeding.txt", {reinterpret_cast<const char*>(data), size});
  try {
    read_seeding(path);
  } catch (const SeedingFileError&) {
  } catch (const std::exception& e) {
    cytosol::fuzz::finding("read_seeding", e);
  }
  return 0;
}
