// Fuzz target: the case parser (harness/case_file.hpp). Any input is a case or a CaseError
// naming the file and key; resolving every tier's points must hold to the same rule.
#include "harness/case_file.hpp"

#include <typeinfo>

#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cytosol::harness;
  static const References refs(std::string(CYTOSOL_SOURCE_DIR) + "/reference");
  const std::string path =
      cytosol::fuzz::write_input("case.json", {reinterpret_cast<const char*>(data), size});
  try {
    const Case c = load_case(path, refs);
    for (const auto& [tier, spec] : c.tiers.items()) resolve_points(c, tier, json::object());
  } catch (const CaseError&) {
  } catch (const std::exception& e) {
    cytosol::fuzz::finding("load_case", e);
  }
  return 0;
}
