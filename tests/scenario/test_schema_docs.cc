// SPDX-License-Identifier: MIT
// docs/scenario.md documents exactly the fields the validator enforces: every field of the
// schema appears on the page as `section.field`, and the page names no field the schema lacks.
#include <gtest/gtest.h>
#include "build_info.h"

#include <regex>
#include <set>

#include "cli_support.h"
#include "scenario/schema.h"
#include "studies/study.h"

namespace armbench::test_schema_docs {
namespace {

// Every schema field has a row `section.field` in docs/scenario.md, and every row there names a
// field of the schema.
TEST(SchemaDocs, EveryFieldIsDocumented) {
  const std::string doc =
      armbench::testing::ReadFile(std::string(ARMBENCH_SOURCE_DIR) + "/docs/scenario.md");
  ASSERT_FALSE(doc.empty());
  std::set<std::string> paths;
  for (const auto& section : ScenarioSchema(RegisteredStudyCatalog())) {
    for (const auto& f : section.fields)
      paths.insert(section.path.empty() ? f.name : section.path + "." + f.name);
    for (const auto& sub : section.subsections)
      paths.insert(section.path.empty() ? sub : section.path + "." + sub);
  }
  for (const auto& p : paths)
    EXPECT_NE(doc.find("| `" + p + "` |"), std::string::npos) << p << " is not in docs/scenario.md";
  // And no table row documents a field that does not exist.
  std::regex row(R"(\n\| `([^`]+)` \|)");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), row); it != std::sregex_iterator();
       ++it)
    EXPECT_TRUE(paths.count((*it)[1].str()))
        << (*it)[1].str() << " is documented but not in the schema";
}

// Each field's row says what the validator enforces: default, type (with its bounds) and
// meaning, exactly as `armbench list --schema` prints them from the same table.
TEST(SchemaDocs, EveryRowMatchesTheSchema) {
  const std::string doc =
      armbench::testing::ReadFile(std::string(ARMBENCH_SOURCE_DIR) + "/docs/scenario.md");
  for (const auto& section : ScenarioSchema(RegisteredStudyCatalog())) {
    for (const auto& f : section.fields) {
      const std::string path = section.path.empty() ? f.name : section.path + "." + f.name;
      std::string def = f.default_value.is_null() ? (f.optional ? "(derived)" : "(required)")
                                                  : f.default_value.dump();
      std::string type = DescribeSpec(f);
      if (!f.choices.empty()) {
        type = "one of:";
        for (const auto& c : f.choices) type += " " + c;
      }
      const std::string row =
          "| `" + path + "` | `" + def + "` | " + type + " | " + f.meaning + " |";
      EXPECT_NE(doc.find(row), std::string::npos) << "docs/scenario.md lacks the row\n" << row;
    }
  }
}

}  // namespace
}  // namespace armbench::test_schema_docs

namespace armbench::test_schema_docs {
namespace {

// docs/plugins.md contains `armbench list`'s output verbatim (regenerate with
// tools/gen_plugins_doc.sh).
TEST(PluginDocs, MatchArmbenchList) {
  const std::string doc =
      armbench::testing::ReadFile(std::string(ARMBENCH_SOURCE_DIR) + "/docs/plugins.md");
  auto r = armbench::testing::RunArmbench("list");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(doc.find("```\n" + r.out + "```\n"), std::string::npos)
      << "docs/plugins.md is stale: regenerate it with tools/gen_plugins_doc.sh";
}

}  // namespace
}  // namespace armbench::test_schema_docs
