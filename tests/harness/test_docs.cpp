// docs/cases.md and the parser share one source: the key tables in the doc are
// exactly what `cytosol schema` prints from the specs the parser validates with.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "harness/docs.hpp"

TEST(Docs, CaseFormatTablesMatchTheParser) {
  std::ifstream in(std::string(CYTOSOL_SOURCE_DIR) + "/docs/cases.md");
  ASSERT_TRUE(in) << "docs/cases.md is missing";
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string tables = cytosol::harness::case_format_markdown();
  EXPECT_NE(doc.str().find(tables), std::string::npos)
      << "docs/cases.md is out of date: regenerate its reference section with `cytosol schema`";
}
