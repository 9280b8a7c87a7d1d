#include <gtest/gtest.h>

#include "prism/variants/shortcut_table.h"

namespace prism::variants {
namespace {

TEST(ShortcutTable, ShippedTableLoadsCleanly) {
  ShortcutTable table;
  DiagnosticList diagnostics;
  EXPECT_TRUE(table.load(builtinShortcutTableText(), "shortcuts.table", diagnostics));
  EXPECT_TRUE(diagnostics.empty());
  EXPECT_EQ(table.shortcuts().size(), ShortcutTable::builtin().shortcuts().size());
}

TEST(ShortcutTable, FwdaddIsTheFiveLightTypes) {
  const Shortcut* fwdadd = ShortcutTable::builtin().find("multi_compile_fwdadd");
  ASSERT_NE(fwdadd, nullptr);
  ASSERT_EQ(fwdadd->sets.size(), 1u);
  EXPECT_EQ(fwdadd->sets[0],
            (std::vector<std::string>{"DIRECTIONAL", "DIRECTIONAL_COOKIE", "POINT", "POINT_COOKIE", "SPOT"}));
}

TEST(ShortcutTable, FogStartsWithTheNoKeywordChoice) {
  const Shortcut* fog = ShortcutTable::builtin().find("multi_compile_fog");
  ASSERT_NE(fog, nullptr);
  EXPECT_EQ(fog->sets[0], (std::vector<std::string>{"", "FOG_LINEAR", "FOG_EXP", "FOG_EXP2"}));
}

TEST(ShortcutTable, UserFilesAddAndReplace) {
  ShortcutTable table = ShortcutTable::builtin();
  DiagnosticList diagnostics;
  EXPECT_TRUE(table.load("# mine\nmulti_compile_fog: _ FOG_LINEAR\nmulti_compile_mine: A B | _ C ; noc=C\n",
                         "mine.table", diagnostics));
  EXPECT_TRUE(diagnostics.empty());
  EXPECT_EQ(table.find("multi_compile_fog")->sets[0], (std::vector<std::string>{"", "FOG_LINEAR"}));
  const Shortcut* mine = table.find("multi_compile_mine");
  ASSERT_NE(mine, nullptr);
  EXPECT_EQ(mine->sets.size(), 2u);
  EXPECT_EQ(mine->options.at("noc"), "C");
  EXPECT_EQ(mine->location.line, 3);
}

TEST(ShortcutTable, ARequirementLeavesOutTheCombinationsWithoutItsAlternatives) {
  ShortcutTable table;
  DiagnosticList diagnostics;
  ASSERT_TRUE(table.load("lights: SUN LAMP SPOT | _ CUBE DEPTH ; off=DEPTH ; CUBE needs LAMP ; DEPTH needs SPOT\n",
                         "t.table", diagnostics));
  const Shortcut* lights = table.find("lights");
  ASSERT_NE(lights, nullptr);
  ASSERT_EQ(lights->requirements.size(), 2u);
  EXPECT_EQ(lights->requirements[0].keyword, "CUBE");
  EXPECT_EQ(lights->requirements[0].anyOf, std::vector<std::string>{"LAMP"});
  EXPECT_EQ(lights->options.at("off"), "DEPTH");
}

struct BadLine {
  const char* text;
  const char* diagnostic;
};

TEST(ShortcutTable, MalformedLinesAreReportedWithTheirColumn) {
  const BadLine cases[] = {
      {"just_a_name", "t.table:1:1: error: expected 'name: keyword sets' in shortcut table"},
      {"bad-name: A", "t.table:1:1: error: invalid shortcut name 'bad-name'"},
      {"x: A | | B", "t.table:1:8: error: empty keyword set in shortcut 'x'"},
      {"x: A |", "t.table:1:6: error: empty keyword set in shortcut 'x'"},
      {"x: A B-C", "t.table:1:6: error: invalid keyword 'B-C' in shortcut 'x'"},
      {"x: A ; opt", "t.table:1:8: error: expected 'option=KEYWORD' or 'KEYWORD needs KEYWORD...' in shortcut 'x'"},
      {"x: A | _ B ; B needs C", "t.table:1:22: error: requirement names 'C', which shortcut 'x' does not declare"},
      {"x: A ; opt=Z", "t.table:1:12: error: option 'opt' removes 'Z', which shortcut 'x' does not declare"},
  };
  for (const BadLine& c : cases) {
    ShortcutTable table;
    DiagnosticList diagnostics;
    EXPECT_FALSE(table.load(c.text, "t.table", diagnostics)) << c.text;
    ASSERT_EQ(diagnostics.size(), 1u) << c.text;
    EXPECT_EQ(formatDiagnostic(diagnostics.items()[0]), c.diagnostic);
    EXPECT_TRUE(table.shortcuts().empty());
  }
}

TEST(ShortcutTable, GoodLinesLoadDespiteBadOnes) {
  ShortcutTable table;
  DiagnosticList diagnostics;
  EXPECT_FALSE(table.load("a: A\nbroken\nb: B\n", "t.table", diagnostics));
  EXPECT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics.items()[0].location.line, 2);
  EXPECT_NE(table.find("a"), nullptr);
  EXPECT_NE(table.find("b"), nullptr);
}

}  // namespace
}  // namespace prism::variants
