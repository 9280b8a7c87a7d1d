// The keyword model: declarations from pragmas, expansion, dedupe,
// skip_variants, stage filtering and selection, checked exhaustively against
// a brute-force model over small keyword alphabets.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include "prism/variants/expansion.h"
#include "prism/variants/keyword_pragmas.h"
#include "prism/variants/selection.h"

namespace prism::variants {
namespace {

Pragma makePragma(const std::string& line, int lineNumber = 1) {
  Pragma pragma;
  pragma.location = {"test.shader", lineNumber, 1};
  size_t pos = 0;
  int column = 9;  // after "#pragma "
  bool first = true;
  while (pos < line.size()) {
    const size_t end = std::min(line.find(' ', pos), line.size());
    const std::string word = line.substr(pos, end - pos);
    if (first)
      pragma.name = word;
    else
      pragma.arguments.push_back({word, {"test.shader", lineNumber, column}});
    column += static_cast<int>(word.size()) + 1;
    first = false;
    pos = end + 1;
  }
  return pragma;
}

VariantSet expand(const std::vector<std::string>& lines, DiagnosticList& diagnostics,
                  ExpansionOptions options = {}) {
  std::vector<Pragma> pragmas;
  for (size_t i = 0; i < lines.size(); ++i) pragmas.push_back(makePragma(lines[i], static_cast<int>(i) + 1));
  const KeywordPragmas collected = collectKeywordPragmas(pragmas, ShortcutTable::builtin(), diagnostics);
  return expandVariants(collected, options, {"test.shader", 1, 1}, diagnostics);
}

VariantSet expand(const std::vector<std::string>& lines) {
  DiagnosticList diagnostics;
  VariantSet set = expand(lines, diagnostics);
  EXPECT_TRUE(diagnostics.empty()) << (diagnostics.empty() ? "" : formatDiagnostic(diagnostics.items()[0]));
  return set;
}

std::vector<std::string> describeAll(const VariantSet& set) {
  std::vector<std::string> out;
  for (const VariantKey& key : set.variants) out.push_back(describeVariant(key, set.space));
  return out;
}

using Strings = std::vector<std::string>;

TEST(KeywordNames, UnderscoreRunsMeanNoKeyword) {
  EXPECT_TRUE(isNoKeyword("_"));
  EXPECT_TRUE(isNoKeyword("__"));
  EXPECT_TRUE(isNoKeyword("_____"));
  EXPECT_FALSE(isNoKeyword(""));
  EXPECT_FALSE(isNoKeyword("_A"));
  EXPECT_TRUE(isValidKeywordName("_NORMALMAP"));
  EXPECT_TRUE(isValidKeywordName("FOG_EXP2"));
  EXPECT_FALSE(isValidKeywordName("__"));
  EXPECT_FALSE(isValidKeywordName("A-B"));
  EXPECT_FALSE(isValidKeywordName("A.B"));
  EXPECT_FALSE(isValidKeywordName("9LIVES"));
  EXPECT_TRUE(isValidKeywordName("LIVES9"));
}

TEST(Declarations, MultiCompileWithOneKeywordIsAlwaysOn) {
  const VariantSet set = expand({"multi_compile A"});
  EXPECT_EQ(describeAll(set), Strings({"A"}));
}

TEST(Declarations, ShaderFeatureWithOneKeywordAddsTheOffChoice) {
  const VariantSet set = expand({"shader_feature A"});
  EXPECT_EQ(describeAll(set), Strings({"<no keywords defined>", "A"}));
  ASSERT_EQ(set.declarations.size(), 1u);
  EXPECT_EQ(set.declarations[0].kind, DeclarationKind::ShaderFeature);
}

TEST(Declarations, ShaderFeatureWithSeveralKeywordsHasNoOffChoice) {
  EXPECT_EQ(describeAll(expand({"shader_feature A B"})), Strings({"A", "B"}));
  EXPECT_EQ(describeAll(expand({"shader_feature _ A B"})), Strings({"<no keywords defined>", "A", "B"}));
}

TEST(Declarations, SuffixesSetScopeAndStages) {
  DiagnosticList diagnostics;
  std::vector<Pragma> pragmas = {makePragma("multi_compile_local _ A"), makePragma("shader_feature_vertex B"),
                                 makePragma("multi_compile_local_fragment _ C"),
                                 makePragma("shader_feature_local_vertex D")};
  const KeywordPragmas p = collectKeywordPragmas(pragmas, ShortcutTable::builtin(), diagnostics);
  EXPECT_TRUE(diagnostics.empty());
  ASSERT_EQ(p.declarations.size(), 4u);
  EXPECT_EQ(p.declarations[0].scope, KeywordScope::Local);
  EXPECT_EQ(p.declarations[0].stages, StageMask::All);
  EXPECT_EQ(p.declarations[1].scope, KeywordScope::Global);
  EXPECT_EQ(p.declarations[1].stages, StageMask::Vertex);
  EXPECT_EQ(p.declarations[2].scope, KeywordScope::Local);
  EXPECT_EQ(p.declarations[2].stages, StageMask::Fragment);
  EXPECT_EQ(p.declarations[3].kind, DeclarationKind::ShaderFeature);
  EXPECT_EQ(p.declarations[3].stages, StageMask::Vertex);
}

TEST(Declarations, InvalidKeywordIsAnErrorAtItsColumn) {
  DiagnosticList diagnostics;
  const VariantSet set = expand({"multi_compile _ A-B C"}, diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(formatDiagnostic(diagnostics.items()[0]),
            "test.shader:1:25: error: invalid keyword name 'A-B': keywords are identifiers (letters, digits and "
            "underscores, not starting with a digit)");
  EXPECT_EQ(describeAll(set), Strings({"<no keywords defined>", "C"}));
}

TEST(Declarations, EmptyDeclarationIsAnError) {
  DiagnosticList diagnostics;
  expand({"shader_feature_local"}, diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics.items()[0].message, "'#pragma shader_feature_local' declares no keywords");
}

TEST(Declarations, UnknownShortcutIsAWarning) {
  DiagnosticList diagnostics;
  const VariantSet set = expand({"multi_compile_fwdbasealpha"}, diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics.items()[0].severity, Severity::Warning);
  EXPECT_EQ(describeAll(set), Strings({"<no keywords defined>"}));
}

TEST(Declarations, OtherPragmasAreIgnored) {
  EXPECT_EQ(describeAll(expand({"vertex vert", "fragment frag", "target 3.0", "only_renderers d3d11"})),
            Strings({"<no keywords defined>"}));
}

TEST(Shortcuts, FwdaddHasFiveLightTypesAndNoOffVariant) {
  EXPECT_EQ(describeAll(expand({"multi_compile_fwdadd"})),
            Strings({"DIRECTIONAL", "DIRECTIONAL_COOKIE", "POINT", "POINT_COOKIE", "SPOT"}));
}

TEST(Shortcuts, FogHasAnOffVariant) {
  EXPECT_EQ(describeAll(expand({"multi_compile_fog"})),
            Strings({"<no keywords defined>", "FOG_LINEAR", "FOG_EXP", "FOG_EXP2"}));
}

TEST(Shortcuts, CountsOfEveryBuiltinShortcut) {
  const std::map<std::string, size_t> expected = {
      {"multi_compile_fwdadd", 5},      {"multi_compile_fwdadd_fullshadows", 15},
      {"multi_compile_fwdbase", 32},    {"multi_compile_shadowcaster", 2},
      {"multi_compile_fog", 4},         {"multi_compile_instancing", 2},
      {"multi_compile_particles", 2},   {"multi_compile_lightpass", 15},
      {"multi_compile_shadowcollector", 4}, {"multi_compile_prepassfinal", 16}};
  for (const Shortcut& shortcut : ShortcutTable::builtin().shortcuts()) {
    ASSERT_TRUE(expected.count(shortcut.name)) << shortcut.name << " has no expected count";
    EXPECT_EQ(expand({shortcut.name}).variants.size(), expected.at(shortcut.name)) << shortcut.name;
  }
  EXPECT_EQ(ShortcutTable::builtin().shortcuts().size(), expected.size());
}

TEST(Shortcuts, FullShadowsPairEachLightTypeWithItsOwnShadow) {
  const VariantSet set = expand({"multi_compile_fwdadd_fullshadows"});
  EXPECT_EQ(describeAll(set),
            Strings({"DIRECTIONAL", "DIRECTIONAL SHADOWS_SCREEN", "DIRECTIONAL SHADOWS_SCREEN SHADOWS_SOFT",
                     "DIRECTIONAL_COOKIE", "DIRECTIONAL_COOKIE SHADOWS_SCREEN",
                     "DIRECTIONAL_COOKIE SHADOWS_SCREEN SHADOWS_SOFT", "POINT", "POINT SHADOWS_CUBE",
                     "POINT SHADOWS_CUBE SHADOWS_SOFT", "POINT_COOKIE", "POINT_COOKIE SHADOWS_CUBE",
                     "POINT_COOKIE SHADOWS_CUBE SHADOWS_SOFT", "SPOT", "SPOT SHADOWS_DEPTH",
                     "SPOT SHADOWS_DEPTH SHADOWS_SOFT"}));
  EXPECT_EQ(set.product, 40u);
  EXPECT_EQ(set.leftOutByRequirements, 25u);
}

TEST(Shortcuts, OptionsRemoveKeywords) {
  const VariantSet set = expand({"multi_compile_fwdbase nolightmap nodirlightmap nodynlightmap novertexlight"});
  EXPECT_EQ(describeAll(set), Strings({"DIRECTIONAL", "DIRECTIONAL SHADOWS_SCREEN"}));
  DiagnosticList diagnostics;
  expand({"multi_compile_fwdbase nosuchoption"}, diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(formatDiagnostic(diagnostics.items()[0]),
            "test.shader:1:31: warning: unknown option 'nosuchoption' for 'multi_compile_fwdbase' is ignored");
}

TEST(Expansion, ProductInDeclarationOrderFirstSetSlowest) {
  EXPECT_EQ(describeAll(expand({"multi_compile A B", "multi_compile _ C", "multi_compile D E"})),
            Strings({"A D", "A E", "A C D", "A C E", "B D", "B E", "B C D", "B C E"}));
}

TEST(Expansion, KeywordsListInDeclarationOrder) {
  const VariantSet set = expand({"multi_compile _ Z", "multi_compile _ A"});
  EXPECT_EQ(describeAll(set), Strings({"<no keywords defined>", "A", "Z", "Z A"}));
}

TEST(Expansion, IdenticalCombinationsCountOnce) {
  VariantSet set = expand({"multi_compile _ A", "multi_compile _ A"});
  EXPECT_EQ(describeAll(set), Strings({"<no keywords defined>", "A"}));
  EXPECT_EQ(set.product, 4u);
  EXPECT_EQ(set.duplicatesRemoved, 2u);
  set = expand({"multi_compile A B", "multi_compile A C"});
  EXPECT_EQ(describeAll(set), Strings({"A", "A C", "A B", "B C"}));
}

TEST(Expansion, SkipVariantsRemovesEveryVariantWithTheKeyword) {
  const VariantSet set = expand({"multi_compile _ A", "multi_compile B C D", "skip_variants C"});
  EXPECT_EQ(describeAll(set), Strings({"B", "D", "A B", "A D"}));
  EXPECT_EQ(set.skippedBySkipVariants, 2u);
}

TEST(Expansion, SkipVariantsOfAnUndeclaredKeywordWarns) {
  DiagnosticList diagnostics;
  const VariantSet set = expand({"multi_compile _ A", "skip_variants NOPE"}, diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(formatDiagnostic(diagnostics.items()[0]),
            "test.shader:2:23: warning: skip_variants names 'NOPE', which no keyword pragma of the pass declares");
  EXPECT_EQ(set.variants.size(), 2u);
}

TEST(Expansion, NoDeclarationsIsOneVariantWithoutKeywords) {
  const VariantSet set = expand({});
  ASSERT_EQ(set.variants.size(), 1u);
  EXPECT_TRUE(set.variants[0].empty());
}

TEST(ExplosionGuard, AtTheLimitExpands) {
  std::vector<std::string> lines;
  for (int i = 0; i < 16; ++i) lines.push_back("multi_compile _ K" + std::to_string(i));
  DiagnosticList diagnostics;
  const VariantSet set = expand(lines, diagnostics);
  EXPECT_TRUE(diagnostics.empty());
  EXPECT_FALSE(set.refused);
  EXPECT_EQ(set.variants.size(), 65536u);
}

TEST(ExplosionGuard, AboveTheLimitIsRefusedNamingEveryLine) {
  std::vector<std::string> lines;
  for (int i = 0; i < 17; ++i) lines.push_back("multi_compile _ K" + std::to_string(i));
  DiagnosticList diagnostics;
  const VariantSet set = expand(lines, diagnostics);
  EXPECT_TRUE(set.refused);
  EXPECT_TRUE(set.variants.empty());
  ASSERT_EQ(diagnostics.size(), 18u);
  EXPECT_EQ(formatDiagnostic(diagnostics.items()[0]),
            "test.shader:1:1: error: pass has 131072 variants (2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 "
            "x 2 x 2 x 2), above the limit of 65536 (raise it with --max-variants)");
  EXPECT_EQ(formatDiagnostic(diagnostics.items()[17]),
            "test.shader:17:1: note: 'multi_compile _ K16' gives 2 choices");
}

TEST(ExplosionGuard, HugeProductsSaturateInsteadOfOverflowing) {
  std::vector<std::string> lines;
  for (int i = 0; i < 70; ++i) lines.push_back("multi_compile _ K" + std::to_string(i));
  DiagnosticList diagnostics;
  const VariantSet set = expand(lines, diagnostics);
  EXPECT_TRUE(set.refused);
  EXPECT_NE(diagnostics.items()[0].message.find("more than 18446744073709551615 variants"), std::string::npos);
}

TEST(ExplosionGuard, LimitIsConfigurable) {
  DiagnosticList diagnostics;
  ExpansionOptions options;
  options.maxVariants = 4;
  const VariantSet set = expand({"multi_compile_fwdadd"}, diagnostics, options);
  EXPECT_TRUE(set.refused);
  EXPECT_TRUE(diagnostics.hasErrors());
}

TEST(ExplosionGuard, MoreKeywordsThanAPassHoldsIsAnError) {
  std::string line = "multi_compile";
  for (int i = 0; i < 300; ++i) line += " K" + std::to_string(i);
  DiagnosticList diagnostics;
  const VariantSet set = expand({line}, diagnostics);
  EXPECT_TRUE(set.refused);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics.items()[0].message, "pass declares more than 256 keywords");
}

// --- exhaustive comparison with a brute-force model ---------------------------

const std::vector<std::string> kAlphabet = {"_", "A", "B", "C"};

// Every non-empty subset of the alphabet, as a declaration's choices.
std::vector<std::vector<std::string>> allDeclarations() {
  std::vector<std::vector<std::string>> result;
  for (unsigned mask = 1; mask < (1u << kAlphabet.size()); ++mask) {
    std::vector<std::string> choices;
    for (size_t i = 0; i < kAlphabet.size(); ++i)
      if (mask & (1u << i)) choices.push_back(kAlphabet[i]);
    result.push_back(choices);
  }
  return result;
}

using KeywordCombination = std::set<std::string>;

// The model: the product in order, as sets, first occurrence kept.
std::vector<KeywordCombination> modelExpansion(const std::vector<std::vector<std::string>>& declarations,
                                               const std::set<std::string>& skipped) {
  std::vector<KeywordCombination> partial = {{}};
  for (const auto& declaration : declarations) {
    std::vector<KeywordCombination> next;
    for (const KeywordCombination& prefix : partial)
      for (const std::string& choice : declaration) {
        KeywordCombination c = prefix;
        if (choice != "_") c.insert(choice);
        next.push_back(c);
      }
    partial = next;
  }
  std::vector<KeywordCombination> result;
  for (const KeywordCombination& c : partial) {
    const bool skip = std::any_of(c.begin(), c.end(), [&](const std::string& k) { return skipped.count(k); });
    if (!skip && std::find(result.begin(), result.end(), c) == result.end()) result.push_back(c);
  }
  return result;
}

KeywordCombination asCombination(const VariantKey& key, const KeywordSpace& space) {
  const std::vector<std::string> names = key.names(space);
  return {names.begin(), names.end()};
}

std::string pragmaLine(const std::vector<std::string>& declaration) {
  std::string line = "multi_compile";
  for (const std::string& choice : declaration) line += " " + choice;
  return line;
}

TEST(ExhaustiveExpansion, MatchesTheModelForEveryCombination) {
  const auto declarations = allDeclarations();
  std::vector<std::vector<std::vector<std::string>>> cases = {{}};
  for (const auto& a : declarations) {
    cases.push_back({a});
    for (const auto& b : declarations) {
      cases.push_back({a, b});
      for (const auto& c : declarations) cases.push_back({a, b, c});
    }
  }
  const std::vector<std::set<std::string>> skips = {{}, {"A"}, {"B", "C"}, {"A", "B", "C"}};
  size_t checked = 0;
  for (const auto& decls : cases) {
    for (const auto& skip : skips) {
      std::vector<std::string> lines;
      for (const auto& d : decls) lines.push_back(pragmaLine(d));
      std::string skipLine = "skip_variants";
      for (const std::string& k : skip) skipLine += " " + k;
      if (!skip.empty()) lines.push_back(skipLine);
      DiagnosticList diagnostics;
      const VariantSet set = expand(lines, diagnostics);
      const auto expected = modelExpansion(decls, skip);
      std::vector<KeywordCombination> actual;
      for (const VariantKey& key : set.variants) actual.push_back(asCombination(key, set.space));
      ASSERT_EQ(actual, expected) << "for: " << ::testing::PrintToString(lines);
      ++checked;
    }
  }
  EXPECT_EQ(checked, (1 + 15 + 15 * 15 + 15 * 15 * 15) * 4u);
}

// --- stage filtering -------------------------------------------------------------

TEST(StageFiltering, EachStageSeesOnlyItsKeywordsOverEveryCombination) {
  const VariantSet set = expand({"multi_compile_vertex _ V", "multi_compile_fragment _ F", "multi_compile _ B",
                                 "shader_feature_local_fragment G"});
  ASSERT_EQ(set.variants.size(), 16u);
  for (const VariantKey& key : set.variants) {
    const KeywordCombination all = asCombination(key, set.space);
    KeywordCombination vertex, fragment;
    for (const std::string& k : all) {
      if (k != "F" && k != "G") vertex.insert(k);
      if (k != "V") fragment.insert(k);
    }
    EXPECT_EQ(asCombination(key.forStage(set.space, StageMask::Vertex), set.space), vertex);
    EXPECT_EQ(asCombination(key.forStage(set.space, StageMask::Fragment), set.space), fragment);
  }
}

TEST(StageFiltering, AKeywordDeclaredForBothStagesIsSeenByBoth) {
  const VariantSet set = expand({"multi_compile_vertex _ K", "multi_compile_fragment _ K"});
  const KeywordId id = *set.space.find("K");
  EXPECT_EQ(set.space.stages(id), StageMask::All);
}

TEST(StageFiltering, FragmentOnlyKeywordsLeaveTheVertexProgramUnchanged) {
  const VariantSet set = expand({"multi_compile _ VERTEXLIGHT_ON", "shader_feature_fragment _ A B C"});
  std::set<std::string> vertexPrograms;
  for (const VariantKey& key : set.variants)
    vertexPrograms.insert(describeVariant(key.forStage(set.space, StageMask::Vertex), set.space));
  EXPECT_EQ(set.variants.size(), 8u);
  EXPECT_EQ(vertexPrograms, (std::set<std::string>{"<no keywords defined>", "VERTEXLIGHT_ON"}));
}

// --- selection ----------------------------------------------------------------------

TEST(Selection, ExactMatchWins) {
  const VariantSet set = expand({"multi_compile_fwdadd"});
  for (const char* light : {"DIRECTIONAL", "DIRECTIONAL_COOKIE", "POINT", "POINT_COOKIE", "SPOT"}) {
    auto selection = selectVariant(set, {light});
    ASSERT_TRUE(selection);
    EXPECT_TRUE(selection->exact);
    EXPECT_EQ(describeVariant(set.variants[selection->index], set.space), light);
  }
}

TEST(Selection, NoMatchFallsBackToTheFirstVariant) {
  const VariantSet set = expand({"multi_compile DIRECTIONAL POINT"});
  auto selection = selectVariant(set, {"SPOT"});
  ASSERT_TRUE(selection);
  EXPECT_FALSE(selection->exact);
  EXPECT_EQ(selection->index, 0u);
  EXPECT_EQ(selection->unknownKeywords, Strings({"SPOT"}));
}

TEST(Selection, KeywordsUnknownToThePassDoNotPreventAnExactMatch) {
  const VariantSet set = expand({"multi_compile _ VERTEXLIGHT_ON"});
  auto selection = selectVariant(set, {"VERTEXLIGHT_ON", "_SOMETHING_ELSE"});
  ASSERT_TRUE(selection);
  EXPECT_TRUE(selection->exact);
  EXPECT_EQ(selection->index, 1u);
}

// A pass declaring Unity 5.4's _OFF lightmap keywords gets them (the renderer
// draws without lightmaps) and its LIGHTMAP_OFF variant exactly; a pass that
// declares none asks for nothing more.
TEST(Selection, NoLightmapKeywordsAreAddedWhereThePassDeclaresThem) {
  const VariantSet v54 = expand({"multi_compile LIGHTMAP_OFF LIGHTMAP_ON", "multi_compile DYNAMICLIGHTMAP_OFF DYNAMICLIGHTMAP_ON",
                                 "multi_compile _ VERTEXLIGHT_ON"});
  const Strings asked = withNoLightmapKeywords(v54, {"VERTEXLIGHT_ON"});
  EXPECT_EQ(asked, Strings({"VERTEXLIGHT_ON", "LIGHTMAP_OFF", "DYNAMICLIGHTMAP_OFF"}));
  auto selection = selectVariant(v54, asked);
  ASSERT_TRUE(selection);
  EXPECT_TRUE(selection->exact);
  EXPECT_EQ(describeVariant(v54.variants[selection->index], v54.space), "LIGHTMAP_OFF DYNAMICLIGHTMAP_OFF VERTEXLIGHT_ON");
  // Without them the request turns none of the lightmap set's keywords on: a fallback.
  EXPECT_FALSE(selectVariant(v54, {"VERTEXLIGHT_ON"})->exact);
  const VariantSet later = expand({"multi_compile _ LIGHTMAP_ON", "multi_compile _ VERTEXLIGHT_ON"});
  EXPECT_EQ(withNoLightmapKeywords(later, {"VERTEXLIGHT_ON"}), Strings({"VERTEXLIGHT_ON"}));
  // Later versions light an object without lightmaps by its probes' SH.
  const VariantSet v2022 = expand({"multi_compile _ LIGHTMAP_ON", "multi_compile _ LIGHTPROBE_SH"});
  EXPECT_EQ(withNoLightmapKeywords(v2022, {}), Strings({"LIGHTPROBE_SH"}));
}

TEST(Selection, EmptySetSelectsNothing) {
  VariantSet empty;
  EXPECT_FALSE(selectVariant(empty, {}));
}

// The model of the rule: most shared keywords, then fewest extra, then first.
size_t modelSelect(const std::vector<KeywordCombination>& variants, const KeywordCombination& requested) {
  size_t best = 0;
  long bestScore = std::numeric_limits<long>::min();
  for (size_t i = 0; i < variants.size(); ++i) {
    if (variants[i] == requested) return i;
    size_t shared = 0;
    for (const std::string& k : variants[i]) shared += requested.count(k);
    const long extra = static_cast<long>(variants[i].size() - shared);
    const long score = static_cast<long>(shared) * 1000 - extra;
    if (score > bestScore) {
      bestScore = score;
      best = i;
    }
  }
  return best;
}

TEST(ExhaustiveSelection, MatchesTheModelForEveryRequest) {
  const auto declarations = allDeclarations();
  const std::vector<std::string> universe = {"A", "B", "C", "D"};
  size_t checked = 0;
  for (const auto& a : declarations)
    for (const auto& b : declarations) {
      const VariantSet set = expand({pragmaLine(a), pragmaLine(b)});
      std::vector<KeywordCombination> model;
      for (const VariantKey& key : set.variants) model.push_back(asCombination(key, set.space));
      for (unsigned mask = 0; mask < (1u << universe.size()); ++mask) {
        std::vector<std::string> requested;
        for (size_t i = 0; i < universe.size(); ++i)
          if (mask & (1u << i)) requested.push_back(universe[i]);
        KeywordCombination known;
        for (const std::string& k : requested)
          if (set.space.find(k)) known.insert(k);
        auto selection = selectVariant(set, requested);
        ASSERT_TRUE(selection);
        const size_t expected = modelSelect(model, known);
        ASSERT_EQ(selection->index, expected) << pragmaLine(a) << " / " << pragmaLine(b) << " asked "
                                              << ::testing::PrintToString(requested);
        EXPECT_EQ(selection->exact, model[expected] == known);
        ++checked;
      }
    }
  EXPECT_EQ(checked, 15u * 15u * 16u);
}

}  // namespace
}  // namespace prism::variants
