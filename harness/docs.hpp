#pragma once
// The case format's reference tables (docs/cases.md), generated from the specs.
#include <string>

namespace cytosol::harness {
std::string case_format_markdown();
}
