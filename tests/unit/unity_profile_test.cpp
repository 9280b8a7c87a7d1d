// Unity compiler profiles (compiler/unity_profile.h): the table reader, the
// built-in versions, -D/-U, and the CLI's --unity-version, --unity-profile,
// --tier, -D and -U end to end.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "prism/compiler/pipeline/unity_defines.h"
#include "prism/compiler/pragma_conditions.h"
#include "prism/compiler/unity_profile.h"
#include "run_command.h"
#include "unity_corpus.h"
#include "temp_dir.h"

namespace prism::test {
namespace {

std::vector<std::string> texts(const DiagnosticList& diagnostics) {
  std::vector<std::string> out;
  for (const Diagnostic& d : diagnostics.items()) out.push_back(formatDiagnostic(d));
  return out;
}

std::vector<std::string> joined(const std::vector<std::pair<std::string, std::string>>& macros) {
  std::vector<std::string> out;
  for (const auto& [name, value] : macros) out.push_back(name + "=" + value);
  return out;
}

TEST(UnityProfile, TheBuiltInProfilesLoadWithoutProblems) {
  UnityProfileTable table;
  for (const BuiltinProfileText& profile : builtinProfileTexts()) {
    DiagnosticList diagnostics;
    EXPECT_TRUE(table.load(profile.text, profile.file, diagnostics)) << profile.file;
    EXPECT_TRUE(diagnostics.empty()) << profile.file << ": " << texts(diagnostics).front();
  }
  EXPECT_EQ(UnityProfileTable::builtin().versionList(), "2022.3, 5.4");
  ASSERT_NE(UnityProfileTable::builtin().find(kDefaultUnityVersion), nullptr);
}

TEST(UnityProfile, TierMacrosAndCgIncludes) {
  const UnityProfile& v54 = *UnityProfileTable::builtin().find("5.4");
  EXPECT_EQ(joined(v54.macrosFor(3)),
            (std::vector<std::string>{"UNITY_VERSION=546", "SHADER_API_D3D11=1", "SHADER_API_DESKTOP=1",
                                      "UNITY_FORCE_CONCATENATE_MATRICES=1", "UNITY_SPECCUBE_BOX_PROJECTION=1",
                                      "UNITY_SPECCUBE_BLENDING=1", "UNITY_ENABLE_REFLECTION_BUFFERS=1",
                                      "UNITY_PBS_USE_BRDF1=1"}));
  EXPECT_EQ(joined(v54.macrosFor(1)).back(), "UNITY_PBS_USE_BRDF3=1");
  EXPECT_EQ(joined(v54.macrosFor(2)).back(), "UNITY_PBS_USE_BRDF2=1");
  EXPECT_EQ(v54.cgIncludes, (std::vector<std::string>{"HLSLSupport.cginc"}));
  const UnityProfile& v2022 = *UnityProfileTable::builtin().find("2022.3");
  EXPECT_EQ(v2022.cgIncludes,
            (std::vector<std::string>{"HLSLSupport.cginc", "UnityShaderVariables.cginc", "UnityShaderUtilities.cginc"}));
  const auto macros = joined(v2022.macrosFor(3));
  for (const char* expected : {"UNITY_VERSION=202239", "SHADER_API_VULKAN=1", "Texture2D_half=Texture2D",
                               "sampler2D_float=sampler2D", "UNITY_HARDWARE_TIER3=1", "UNITY_PBS_USE_BRDF1=1"})
    EXPECT_NE(std::find(macros.begin(), macros.end(), expected), macros.end()) << expected;
  EXPECT_NE(profileHash(v54, 3), profileHash(v54, 2));
  EXPECT_NE(profileHash(v54, 3), profileHash(v2022, 3));
  // 2022.3's includes set UNITY_REVERSED_Z on Vulkan; 5.4's D3D11 path does not.
  EXPECT_FALSE(v54.reversedClipDepth);
  EXPECT_TRUE(v2022.reversedClipDepth);
  UnityProfile reversed = v54;
  reversed.reversedClipDepth = true;
  EXPECT_NE(profileHash(reversed, 3), profileHash(v54, 3));
}

// 5.4's multi_compile_fwdbase declares LIGHTMAP_OFF and DYNAMICLIGHTMAP_OFF
// (its engine's keywords for an object without lightmaps); 2022.3 keeps the
// built-in table's `_`.
TEST(UnityProfile, ShortcutLinesGiveAVersionItsKeywordSets) {
  using Sets = std::vector<std::vector<std::string>>;
  const UnityProfile& v54 = *UnityProfileTable::builtin().find("5.4");
  const UnityProfile& v2022 = *UnityProfileTable::builtin().find("2022.3");
  ASSERT_NE(v54.shortcuts.find("multi_compile_fwdbase"), nullptr);
  EXPECT_EQ(v54.shortcuts.find("multi_compile_fwdbase")->sets,
            (Sets{{"DIRECTIONAL"}, {"LIGHTMAP_OFF", "LIGHTMAP_ON"}, {"", "DIRLIGHTMAP_COMBINED"},
                  {"DYNAMICLIGHTMAP_OFF", "DYNAMICLIGHTMAP_ON"}, {"", "SHADOWS_SCREEN"}, {"", "VERTEXLIGHT_ON"}}));
  EXPECT_EQ(v54.shortcuts.find("multi_compile_fwdbase")->options.at("nolightmap"), "LIGHTMAP_ON");
  EXPECT_EQ(v54.shortcuts.find("multi_compile_prepassfinal")->sets,
            (Sets{{"LIGHTMAP_OFF", "LIGHTMAP_ON"}, {"", "DIRLIGHTMAP_COMBINED"},
                  {"DYNAMICLIGHTMAP_OFF", "DYNAMICLIGHTMAP_ON"}, {"", "UNITY_HDR_ON"}}));
  EXPECT_EQ(v54.shortcuts.find("multi_compile_fwdadd")->sets,
            variants::ShortcutTable::builtin().find("multi_compile_fwdadd")->sets);
  // 2022.3's is the table's with LIGHTPROBE_SH before VERTEXLIGHT_ON.
  Sets v2022Fwdbase = variants::ShortcutTable::builtin().find("multi_compile_fwdbase")->sets;
  v2022Fwdbase.insert(v2022Fwdbase.end() - 1, {"", "LIGHTPROBE_SH"});
  EXPECT_EQ(v2022.shortcuts.find("multi_compile_fwdbase")->sets, v2022Fwdbase);
  EXPECT_EQ(v2022.shortcuts.find("multi_compile_fwdbase")->sets[1], (std::vector<std::string>{"", "LIGHTMAP_ON"}));

  // A file's shortcut lines, located in the file; they are part of the hash.
  UnityProfileTable table;
  DiagnosticList diagnostics;
  ASSERT_TRUE(table.load("version: 9.1\nshortcut: multi_compile_fog: _ FOG_LINEAR\n", "mine.profile", diagnostics));
  EXPECT_TRUE(diagnostics.empty());
  const UnityProfile& mine = *table.find("9.1");
  EXPECT_EQ(mine.shortcuts.find("multi_compile_fog")->sets, (Sets{{"", "FOG_LINEAR"}}));
  EXPECT_EQ(mine.shortcuts.find("multi_compile_fog")->location.line, 2);
  EXPECT_EQ(mine.shortcuts.find("multi_compile_fog")->location.column, 11);
  UnityProfile plain = mine;
  plain.shortcutLines.clear();
  EXPECT_NE(profileHash(plain, 3), profileHash(mine, 3));
}

TEST(UnityProfile, AFileAddsOrReplacesAVersion) {
  UnityProfileTable table = UnityProfileTable::builtin();
  DiagnosticList diagnostics;
  ASSERT_TRUE(table.load("version: 5.4\ndefine: SHADER_API_GLCORE\ndefine: UNITY_VERSION 547 # patched\n",
                         "mine.profile", diagnostics));
  ASSERT_TRUE(table.load("version: 2017.4\ndefine: UNITY_VERSION 201749\n", "old.profile", diagnostics));
  EXPECT_TRUE(diagnostics.empty());
  EXPECT_EQ(table.versionList(), "2017.4, 2022.3, 5.4");
  EXPECT_EQ(joined(table.find("5.4")->macrosFor(3)), (std::vector<std::string>{"SHADER_API_GLCORE=1", "UNITY_VERSION=547"}));
  EXPECT_EQ(table.find("5.4")->file, "mine.profile");
}

// Each malformed line is reported where it is, and a file with errors adds nothing.
TEST(UnityProfile, MalformedLinesAreReportedAtTheirLineAndColumn) {
  struct Case {
    std::string text;
    std::string diagnostic;
  };
  const Case cases[] = {
      {"version: 9.1\nSHADER_API_D3D11 1\n",
       "bad.profile:2:1: error: expected 'version:', 'define:', 'tier1:'..'tier3:', 'cginclude:', 'clip-depth:' or 'shortcut:' in compiler profile"},
      {"version: 9.1\n  undefine: X\n",
       "bad.profile:2:3: error: unknown line 'undefine:' in compiler profile (expected version, define, tier1..tier3, cginclude, clip-depth or shortcut)"},
      {"version: 9.1\ntier4: X\n",
       "bad.profile:2:1: error: unknown line 'tier4:' in compiler profile (expected version, define, tier1..tier3, cginclude, clip-depth or shortcut)"},
      {"version: 9.1\ndefine:   1X 2\n",
       "bad.profile:2:11: error: invalid macro name '1X': a macro name is a letter or '_' followed by letters, digits and '_'"},
      {"version: 9.1\ndefine:\n", "bad.profile:2:8: error: expected a macro name after 'define:'"},
      {"version: 9.1\ndefine: SHADER_TARGET 30\n",
       "bad.profile:2:9: error: 'SHADER_TARGET' is set by the compiler from the shader and the options, not by a profile"},
      {"version: 9.1\ndefine: A\ntier2: A 2\n", "bad.profile:3:8: error: macro 'A' is already defined at line 2"},
      {"version: 9.1\nversion: 9.2\n",
       "bad.profile:2:1: error: second 'version:' line (the first is line 1); a profile file describes one Unity version"},
      {"version: five point four\n", "bad.profile:1:10: error: expected a version such as 5.4 after 'version:'"},
      {"# only a comment\ndefine: A\n", "bad.profile:1:1: error: no 'version:' line: a profile names the Unity version it describes"},
      {"version: 9.1\ncginclude: \"HLSLSupport.cginc\"\n",
       "bad.profile:2:12: error: expected a file name, without quotes, after 'cginclude:'"},
      {"version: 9.1\nclip-depth: upside-down\n", "bad.profile:2:13: error: expected 'standard' or 'reversed' after 'clip-depth:'"},
      {"version: 9.1\n\nshortcut: multi_compile_x: A 9B\n",
       "bad.profile:3:30: error: invalid keyword '9B' in shortcut 'multi_compile_x'"},
  };
  for (const Case& c : cases) {
    UnityProfileTable table;
    DiagnosticList diagnostics;
    EXPECT_FALSE(table.load(c.text, "bad.profile", diagnostics)) << c.text;
    ASSERT_EQ(diagnostics.items().size(), 1u) << c.text;
    EXPECT_EQ(texts(diagnostics)[0], c.diagnostic);
    EXPECT_TRUE(table.profiles().empty());
  }
  // Different tiers may each define a macro.
  UnityProfileTable table;
  DiagnosticList diagnostics;
  EXPECT_TRUE(table.load("version: 9.1\ntier1: A 1\ntier2: A 2\n", "ok.profile", diagnostics));
}

TEST(MacroEdits, DefineAndUndefineArguments) {
  std::string error;
  auto edit = parseDefineArgument("FOO", error);
  ASSERT_TRUE(edit);
  EXPECT_EQ(edit->text(), "-DFOO=1");
  edit = parseDefineArgument("FOO=a=b", error);
  ASSERT_TRUE(edit);
  EXPECT_EQ(*edit->value, "a=b");
  edit = parseDefineArgument("EMPTY=", error);
  ASSERT_TRUE(edit);
  EXPECT_EQ(edit->text(), "-DEMPTY=");
  EXPECT_EQ(parseUndefineArgument("BAR", error)->text(), "-UBAR");
  EXPECT_FALSE(parseDefineArgument("1X", error));
  EXPECT_EQ(error, "-D '1X' is not a macro name: a letter or '_' followed by letters, digits and '_'");
  EXPECT_FALSE(parseDefineArgument("=3", error));
  EXPECT_EQ(error, "-D needs a macro name before '='");
  EXPECT_FALSE(parseDefineArgument("", error));
  EXPECT_EQ(error, "-D needs a macro name");
  EXPECT_FALSE(parseUndefineArgument("A-B", error));
  EXPECT_EQ(error, "-U 'A-B' is not a macro name: a letter or '_' followed by letters, digits and '_'");
}

// -D/-U come after the profile and the compiler's own macros; keywords last, always defined.
TEST(MacroEdits, AppliedAfterTheProfileBeforeTheKeywords) {
  pipeline::StageDefineInputs inputs;
  inputs.colorSpace = scene::ColorSpace::Linear;
  inputs.tier = 1;
  inputs.keywords = {"POINT"};
  inputs.edits = {{"UNITY_VERSION", std::string("999")}, {"SHADER_API_D3D11", std::nullopt},
                  {"EXTRA", std::string("x y")}, {"POINT", std::nullopt}, {"EXTRA", std::nullopt},
                  {"EXTRA", std::string("2")}};
  std::vector<std::string> macros;
  for (const auto& m : pipeline::unityPredefinedMacros(inputs)) macros.push_back(m.name + "=" + m.value);
  EXPECT_EQ(macros, (std::vector<std::string>{"UNITY_VERSION=999", "SHADER_API_DESKTOP=1",
                                              "UNITY_FORCE_CONCATENATE_MATRICES=1", "UNITY_SPECCUBE_BOX_PROJECTION=1",
                                              "UNITY_SPECCUBE_BLENDING=1", "UNITY_ENABLE_REFLECTION_BUFFERS=1",
                                              "UNITY_PBS_USE_BRDF3=1", "SHADER_TARGET=25", "SHADER_STAGE_VERTEX=1",
                                              "EXTRA=2", "POINT=1"}));
}

const std::string kTutorial = "examples/tutorial/My First Lighting Shader.shader";
const std::string kDefines = "tests/fixtures/compile/defines.shader";

TEST(CliProfiles, UnknownVersionsBadTiersAndBadDefinesAreUsageErrors) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::string out = "/nonexistent/prism-out";
  const Case cases[] = {
      {{"compile", "--unity-version", "9.9", kTutorial, "-o", out},
       "prism compile: unknown Unity version '9.9'; known versions: 2022.3, 5.4"},
      {{"variants", "--unity-version=4", kTutorial}, "prism variants: unknown Unity version '4'; known versions: 2022.3, 5.4"},
      {{"compile", "--tier", "4", kTutorial, "-o", out}, "prism compile: --tier is 1, 2 or 3, got '4'"},
      {{"compile", "-D", "1X", kTutorial, "-o", out},
       "prism compile: -D '1X' is not a macro name: a letter or '_' followed by letters, digits and '_'"},
      {{"compile", "-D=3", kTutorial, "-o", out}, "prism compile: -D needs a macro name before '='"},
      {{"collect", "-D", "", "examples/scenes/point-light.scene.json", "-o", out}, "prism collect: -D needs a macro name"},
      {{"render", "-UA.B", "examples/scenes/point-light.scene.json", "-o", out},
       "prism render: -U 'A.B' is not a macro name: a letter or '_' followed by letters, digits and '_'"},
      {{"validate", "-D", "X-Y", kTutorial},
       "prism validate: -D 'X-Y' is not a macro name: a letter or '_' followed by letters, digits and '_'"},
      {{"variants", "-D", "=1", kTutorial}, "prism variants: -D needs a macro name before '='"},
  };
  for (const Case& c : cases) {
    const auto r = runPrism(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.message;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), c.message);
  }
}

TEST(CliProfiles, AProfileFileAddsAVersionAndABrokenOneIsAnInputError) {
  TempDir dir;
  const std::string good = dir.str() + "/mine.profile";
  writeFile(good, "version: 1.0\ndefine: SHADER_API_D3D11\ntier3: UNITY_PBS_USE_BRDF2\n");
  const auto r = runPrism({"compile", "--no-cache", "--unity-profile", good, "--unity-version", "1.0", kDefines, "-o",
                           dir.str() + "/out"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto manifest = nlohmann::json::parse(readFileOrEmpty(dir.str() + "/out/defines.manifest.json"));
  EXPECT_EQ(manifest["options"]["unity"]["version"], "1.0");
  const std::string bad = dir.str() + "/bad.profile";
  writeFile(bad, "version: 1.0\ndefine: 9LIVES\n");
  const auto b = runPrism({"compile", "--unity-profile", bad, kDefines, "-o", dir.str() + "/out"});
  EXPECT_EQ(b.exitCode, 1);
  EXPECT_EQ(b.err, bad + ":2:9: error: invalid macro name '9LIVES': a macro name is a letter or '_' followed by "
                         "letters, digits and '_'\n"
                         "   2 | define: 9LIVES\n"
                         "     |         ^~~~~~\n");
}

// A different -D compiles a different program and never hits the cache entry of another.
TEST(CliProfiles, DefinesChangeTheResultAndTheCacheKey) {
  TempDir dir;
  const std::string cache = dir.str() + "/cache";
  auto build = [&](const std::vector<std::string>& extra, const std::string& out) {
    std::vector<std::string> args = {"compile", "--json", "--cache", cache, kDefines, "-o", dir.str() + "/" + out};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = runPrism(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const auto stats = nlohmann::json::parse(r.out)["shaders"][0];
    const auto manifest = nlohmann::json::parse(readFileOrEmpty(dir.str() + "/" + out + "/defines.manifest.json"));
    return std::make_pair(stats, manifest["passes"][0]["variants"][0]["fragment"].get<std::string>());
  };
  const auto [plain, plainBlob] = build({}, "plain");
  EXPECT_EQ(plain["cacheHits"], 0);
  const auto [tinted, tintedBlob] = build({"-DTINT=0.5"}, "tinted");
  EXPECT_EQ(tinted["cacheHits"], 0);  // not even the vertex stage, which reads no TINT: the key names the -D
  EXPECT_NE(tintedBlob, plainBlob);
  // Without the build records, which would write the outputs without looking up any program.
  std::filesystem::remove_all(cache + "/records");
  const auto [again, againBlob] = build({"-DTINT=0.5"}, "again");
  EXPECT_EQ(again["fromRecord"], false);
  EXPECT_EQ(again["cacheHits"], 2);
  EXPECT_EQ(againBlob, tintedBlob);
  // -U of a profile macro changes the program too; the tier as well.
  const auto [noApi, noApiBlob] = build({"-U", "SHADER_API_D3D11"}, "no-api");
  EXPECT_NE(noApiBlob, plainBlob);
  const auto [tier2, tier2Blob] = build({"--tier", "2"}, "tier2");
  EXPECT_NE(tier2Blob, plainBlob);
  EXPECT_EQ(tier2["cacheHits"], 0);
}

}  // namespace
}  // namespace prism::test

namespace prism::test {
namespace {


// The tutorial compiles unmodified against each version's include folder with
// that version's profile, without a single -D.
TEST(UnityCorpus, TheTutorialCompilesAgainstUnitysOwnIncludes) {
  const auto found = unityCorpus();
  if (!found) GTEST_SKIP() << unityCorpusMissing();
  const std::string corpus = *found;
  for (const auto& [version, folder] : {std::pair<std::string, std::string>{"5.4", "builtin_shaders-5.4.6f3"},
                                        {"2022.3", "builtin_shaders-2022.3.62f1"}}) {
    TempDir out;
    const std::string includes = corpus + "/" + folder + "/CGIncludes";
    const std::string depfile = out.str() + "/tutorial.d";
    const auto r = runPrism({"compile", "--no-cache", "--json", "--unity-version", version, "-I", includes,
                             "--depfile", depfile, "examples/tutorial/My First Lighting Shader.shader", "-o", out.str()});
    ASSERT_EQ(r.exitCode, 0) << version << ":\n" << r.err;
    EXPECT_EQ(r.err.find("error"), std::string::npos) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["shaders"][0]["variants"], 7) << version;
    // Unity's includes were read, not the bundled library's (-I comes first).
    const std::string read = readFileOrEmpty(depfile);
    // (By the folder's name: the corpus may be reached through a symbolic link.)
    EXPECT_NE(read.find(folder + "/CGIncludes/UnityPBSLighting.cginc"), std::string::npos) << read;
    EXPECT_EQ(read.find("/shaderlib/"), std::string::npos) << read;
    const auto manifest = nlohmann::json::parse(readFileOrEmpty(out.str() + "/My First Lighting Shader.manifest.json"));
    EXPECT_EQ(manifest["options"]["unity"]["version"], version);
  }
}

}  // namespace
}  // namespace prism::test

namespace prism::test {
namespace {

TEST(PragmaConditions, EvaluatesIntegerExpressionsWithTheMacros) {
  PragmaConditions c({{"UNITY_VERSION", "546"}, {"ONE", "1"}, {"ALIAS", "ONE + 1"}, {"EMPTY", ""}});
  EXPECT_EQ(c.evaluate("UNITY_VERSION >= 540 && defined(ONE)"), 1);
  EXPECT_EQ(c.evaluate("defined ONE && !defined(TWO)"), 1);
  EXPECT_EQ(c.evaluate("ALIAS * 3 == 6 ? 7 : 8"), 7);
  EXPECT_EQ(c.evaluate("UNKNOWN || (0x10 >> 4) - 1"), 0);
  EXPECT_EQ(c.evaluate("1 << 2 | 1"), 5);
  EXPECT_EQ(c.evaluate("1.5 > 1"), std::nullopt);  // floating point: unreadable
  EXPECT_EQ(c.evaluate("F(1)"), std::nullopt);     // function-like
  EXPECT_EQ(c.evaluate("EMPTY"), std::nullopt);
  EXPECT_EQ(c.evaluate("1 / 0"), std::nullopt);
}

// Which multi_compile lines of the fixture count, as `prism variants --json` lists their options.
std::vector<std::string> countedSets(const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"variants", "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back("tests/fixtures/compile/conditional-pragmas.shader");
  const auto r = runPrism(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out)["shaders"][0];
  std::vector<std::string> sets;
  for (const auto& set : report["passes"][0]["keywordSets"]) sets.push_back(set["options"].back());
  return sets;
}

TEST(PragmaConditions, PragmasInsideConditionalsFollowTheProfileAndDefines) {
  EXPECT_EQ(countedSets({}), (std::vector<std::string>{"OLD_ONLY", "UNREADABLE_KEPT", "UNREADABLE_ELSE_KEPT"}));
  EXPECT_EQ(countedSets({"-DEXTRA_FOG"}),
            (std::vector<std::string>{"FOG_EXP2", "OLD_ONLY", "UNREADABLE_KEPT", "UNREADABLE_ELSE_KEPT"}));
  EXPECT_EQ(countedSets({"--unity-version", "2022.3"}),
            (std::vector<std::string>{"NEW_ONLY", "UNREADABLE_KEPT", "UNREADABLE_ELSE_KEPT"}));
  EXPECT_EQ(countedSets({"-U", "SHADER_API_D3D11"}),
            (std::vector<std::string>{"NEVER", "UNREADABLE_KEPT", "UNREADABLE_ELSE_KEPT"}));
  // prism compile expands the same way.
  TempDir out;
  const auto r = runPrism({"compile", "--no-cache", "--json", "-DEXTRA_FOG", "tests/fixtures/compile/conditional-pragmas.shader",
                           "-o", out.str()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["shaders"][0]["variants"], 4 * 2 * 2 * 2);
}

}  // namespace
}  // namespace prism::test
