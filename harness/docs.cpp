#include "harness/docs.hpp"

#include <sstream>

#include "harness/case_file.hpp"
#include "harness/effects.hpp"
#include "harness/protocol.hpp"

namespace cytosol::harness {
namespace {
void key_table(std::ostringstream& s, const std::vector<TopKey>& keys) {
  s << "| key | type | required | meaning |\n|---|---|---|---|\n";
  for (const auto& k : keys)
    s << "| `" << k.key << "` | " << k.type << " | " << (k.required ? "yes" : "no") << " | "
      << k.doc << " |\n";
}
}  // namespace

std::string case_format_markdown() {
  std::ostringstream s;
  s << "### Top-level keys\n\n";
  key_table(s, case_keys());
  s << "\n### Check keys\n\n";
  key_table(s, check_keys());
  s << "\n### Effects\n\n| effect | what it is |\n|---|---|\n";
  for (const auto& e : effects()) s << "| `" << e.name << "` | " << e.doc << " |\n";
  for (const auto& p : protocols()) {
    s << "\n### Protocol `" << p.name << "`\n\n" << p.doc << "\n\nEffects: required ";
    for (const auto& e : p.required_effects) s << "`" << e << "` ";
    s << "; optional ";
    for (const auto& e : p.optional_effects) s << "`" << e << "` ";
    s << "\n\n| parameter | expected | default | meaning |\n|---|---|---|---|\n";
    for (const auto& k : p.parameters)
      s << "| `" << k.key << "` | " << k.expected() << " | "
        << (k.default_value.is_null() ? "required" : k.default_value.dump()) << " | " << k.doc
        << " |\n";
    s << "\n| measure | unit | measured | meaning |\n|---|---|---|---|\n";
    for (const auto& m : p.measures)
      s << "| `" << m.name << "` | " << m.unit << " | " << (m.when.empty() ? "every point" : m.when)
        << " | " << m.doc << " |\n";
  }
  return s.str();
}

}  // namespace cytosol::harness
