// The `prism` executable end to end: usage errors, help, exit codes, formats.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "prism/scene/png.h"
#include "run_command.h"
#include "temp_dir.h"

namespace prism::test {
namespace {

const std::string kTutorial = "examples/tutorial/My First Lighting Shader.shader";

TEST(Cli, NoArgumentsIsAUsageError) {
  const auto r = runPrism({});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("usage: prism <command>"), std::string::npos);
}

TEST(Cli, EveryCommandHasHelp) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"--help"}, {"variants", "--help"}, {"variants", "-h"}}) {
    const auto r = runPrism(args);
    EXPECT_EQ(r.exitCode, 0) << args[0];
    EXPECT_NE(r.out.find("usage: prism"), std::string::npos);
    EXPECT_EQ(r.err, "");
  }
}

// --version names the libraries prism was built with and the Vulkan it finds.
TEST(Cli, VersionListsTheLibrariesAndVulkan) {
  const auto r = runPrism({"--version"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.rfind("prism " PRISM_TEST_VERSION "\n", 0), 0u) << r.out;
  for (const char* line : {"\n  glslang 1", "\n  SPIRV-Tools v", "\n  SPIRV-Cross C API ", "\n  Vulkan headers 1.",
                           "\n  Vulkan loader 1.", "\n  Vulkan driver "})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " in:\n" << r.out;
  // The allocator the build links (PRISM_MIMALLOC), or none.
  const std::string allocator = PRISM_TEST_ALLOCATOR;
  EXPECT_EQ(r.out.find("\n  mimalloc 2.") != std::string::npos, allocator == "mimalloc") << r.out;
}

// `prism help COMMAND` is `prism COMMAND --help`.
TEST(Cli, CompileSummaryCountsInTheSingularForOne) {
  TempDir dir;
  const auto r = runPrism({"compile", "--no-cache", "tests/fixtures/render/unconsumed-vertex-output.shader", "-o", dir.str()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "tests/fixtures/render/unconsumed-vertex-output.shader: 1 variant, 2 unique stage programs (2 compiled, "
                   "0 from cache), 2 blobs, 1240 bytes -> " + dir.str() + "/unconsumed-vertex-output.manifest.json\n");
}

TEST(Cli, HelpCommandShowsTheCommandsHelp) {
  for (const char* command : {"compile", "render", "reflect", "variants", "embed", "collect", "validate"}) {
    const auto help = runPrism({"help", command});
    EXPECT_EQ(help.exitCode, 0) << command;
    EXPECT_EQ(help.out, runPrism({command, "--help"}).out) << command;
    EXPECT_EQ(help.out.rfind(std::string("usage: prism ") + command, 0), 0u) << help.out;
  }
  const auto plain = runPrism({"help"});
  EXPECT_EQ(plain.exitCode, 0);
  EXPECT_NE(plain.out.find("Run 'prism help <command>'"), std::string::npos) << plain.out;
  const auto unknown = runPrism({"help", "frobnicate"});
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_EQ(unknown.err.substr(0, unknown.err.find('\n')), "prism help: unknown command 'frobnicate'");
}

TEST(Cli, UsageErrorsExitWithTwo) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const Case cases[] = {
      {{"frobnicate"}, "prism: unknown command 'frobnicate'"},
      {{"variants"}, "prism variants: no input files"},
      {{"variants", "--bogus", kTutorial}, "prism variants: unknown option '--bogus'"},
      {{"variants", "--max-variants", "lots", kTutorial},
       "prism variants: --max-variants needs a positive whole number, got 'lots'"},
      {{"variants", "--max-variants"}, "prism variants: option '--max-variants' needs a value"},
      {{"variants", "--diagnostics-format=xml", kTutorial},
       "prism variants: --diagnostics-format is text or json, got 'xml'"},
      {{"variants", "--json", "--json", kTutorial}, "prism variants: option '--json' given twice"},
  };
  for (const Case& c : cases) {
    const auto r = runPrism(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.message;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), c.message);
    EXPECT_EQ(r.out, "");
  }
}

TEST(Cli, MissingFileIsAnInputError) {
  const auto r = runPrism({"variants", "no/such.shader"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, "no/such.shader: error: cannot open file: No such file or directory\n");
  EXPECT_EQ(r.out, "");
}

TEST(Cli, JsonDiagnosticsFormat) {
  const auto r = runPrism({"variants", "--diagnostics-format=json", "no/such.shader"});
  EXPECT_EQ(r.exitCode, 1);
  const auto j = nlohmann::json::parse(r.err);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["severity"], "error");
  EXPECT_EQ(j[0]["file"], "no/such.shader");
  EXPECT_EQ(j[0]["message"], "cannot open file: No such file or directory");
}

TEST(Cli, OneFileAndSeveralGiveTheSameJsonShapeAndTextWithHeaders) {
  auto r = runPrism({"variants", "--json", kTutorial, kTutorial});
  EXPECT_EQ(r.exitCode, 0);
  const auto two = nlohmann::json::parse(r.out);
  ASSERT_TRUE(two.is_object());
  EXPECT_EQ(two.begin().key(), "formatVersion");
  EXPECT_EQ(two["formatVersion"], 1);
  ASSERT_EQ(two["shaders"].size(), 2u);
  EXPECT_EQ(two["shaders"][1]["passes"][1]["variantCount"], 5);
  r = runPrism({"variants", "--json", kTutorial});
  const auto one = nlohmann::json::parse(r.out);
  ASSERT_EQ(one["shaders"].size(), 1u);
  EXPECT_EQ(one["shaders"][0], two["shaders"][0]);
  r = runPrism({"variants", kTutorial, kTutorial});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out.find("// Shader \"Custom/My First Lighting Shader\" (" + kTutorial + ")\n// Total snippets: 2\n"), 0u);
  EXPECT_NE(r.out.find("\n\n// Shader \"Custom/My First Lighting Shader\""), std::string::npos);
}

TEST(Cli, MaxVariantsRefusesLargePasses) {
  const auto r = runPrism({"variants", "--max-variants", "4", kTutorial});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("pass has 5 variants (5), above the limit of 4 (raise it with --max-variants)"),
            std::string::npos);
}

TEST(Cli, ListLimitCutsTheJsonVariantList) {
  const auto r = runPrism({"variants", "--json", "--list-limit", "2", kTutorial});
  const auto j = nlohmann::json::parse(r.out)["shaders"][0];
  EXPECT_EQ(j["passes"][1]["variantCount"], 5);
  EXPECT_EQ(j["passes"][1]["variants"].size(), 2u);
  EXPECT_EQ(j["passes"][1]["variantsTruncated"], true);
  EXPECT_EQ(j["passes"][0]["variantsTruncated"], false);
}

TEST(Cli, UserShortcutTables) {
  const std::string dir = std::filesystem::temp_directory_path() / "prism-cli-test";
  std::filesystem::create_directories(dir);
  writeFile(dir + "/mine.table", "multi_compile_fwdadd: DIRECTIONAL POINT\n");
  writeFile(dir + "/bad.table", "oops\n");
  auto r = runPrism({"variants", "--shortcuts", dir + "/mine.table", kTutorial});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("DIRECTIONAL POINT\n2 keyword variants.\n"), std::string::npos);
  r = runPrism({"variants", "--shortcuts", dir + "/bad.table", kTutorial});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, dir + "/bad.table:1:1: error: expected 'name: keyword sets' in shortcut table\n"
                   "   1 | oops\n"
                   "     | ^~~~\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace prism::test

namespace prism::test {
namespace {

TEST(CliCompile, UsageErrors) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const Case cases[] = {
      {{"compile", kTutorial}, "prism compile: no output folder: give -o DIR"},
      {{"compile", "-o", "/tmp/x"}, "prism compile: no input files"},
      {{"compile", "-O3", kTutorial, "-o", "/tmp/x"}, "prism compile: --optimize is none, size or performance, got '3'"},
      {{"compile", "-j0", kTutorial, "-o", "/tmp/x"}, "prism compile: --jobs needs a whole number from 1 to 1024, got '0'"},
      {{"compile", "--emit", "glsl,wgsl", kTutorial, "-o", "/tmp/x"},
       "prism compile: --emit takes glsl, glsl-vk, glsl-gl, msl and hlsl, got 'wgsl'"},
      {{"compile", "--path-prefix-map", "/src", kTutorial, "-o", "/tmp/x"},
       "prism compile: --path-prefix-map takes OLD=NEW with OLD not empty, got '/src'"},
      {{"compile", "--cache", "/tmp/c", "--no-cache", kTutorial, "-o", "/tmp/x"},
       "prism compile: --cache and --no-cache contradict"},
      {{"compile", "--color-space", "srgb", kTutorial, "-o", "/tmp/x"},
       "prism compile: --color-space is gamma or linear, got 'srgb'"},
      {{"reflect"}, "prism reflect: give one manifest or .spv file"},
  };
  for (const Case& c : cases) {
    const auto r = runPrism(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.message;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), c.message);
  }
  for (const char* command : {"compile", "reflect"}) {
    const auto r = runPrism({command, "--help"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out.find(std::string("usage: prism ") + command), 0u);
  }
}

TEST(CliCompile, ABrokenShaderWritesNothing) {
  const std::string out = std::filesystem::temp_directory_path() / "prism-cli-broken";
  std::filesystem::remove_all(out);
  const auto r = runPrism({"compile", "--no-cache", "tests/fixtures/compile/error-in-include.shader", "-o", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("tests/fixtures/compile/sub/broken.cginc:3:10: error: 'undefinedColor': unknown variable"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out + "/error-in-include.manifest.json"));
}

// --trace: every step of the build as a span on its thread, in Chrome's trace format.
TEST(CliCompile, TraceRecordsEveryStepOfTheBuildOnItsThread) {
  TempDir out;
  const std::string trace = out.str() + "/build.trace.json";
  auto r = runPrism({"compile", "--no-cache", "-q", "-j", "2", "--trace", trace, kTutorial, "-o", out.str()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto events = nlohmann::json::parse(readFileOrEmpty(trace))["traceEvents"];
  std::map<std::string, size_t> spans;
  std::set<int> threads;
  for (const auto& e : events) {
    if (e["ph"] != "X") continue;
    ++spans[e["name"].get<std::string>()];
    threads.insert(e["tid"].get<int>());
    EXPECT_GE(e["dur"].get<int64_t>(), 0);
    if (e.contains("args")) EXPECT_EQ(e["args"]["shader"], kTutorial);
  }
  // 14 stage programs, 14 preprocessed texts and 14 unique programs; one shader.
  for (const char* step : {"parse and expand", "dedupe", "link", "manifest", "write"}) EXPECT_EQ(spans[step], 1u) << step;
  for (const char* step : {"preprocess", "program", "glslang", "optimize", "reflect", "strip and validate"})
    EXPECT_EQ(spans[step], 14u) << step;
  EXPECT_LE(threads.size(), 2u);
  EXPECT_EQ(runPrism({"compile", "--trace", "-", kTutorial, "-o", out.str()}).exitCode, 2);
}

TEST(CliCompile, JsonStatsAndReflectOfManifestAndSpirv) {
  const std::string out = std::filesystem::temp_directory_path() / "prism-cli-compile";
  std::filesystem::remove_all(out);
  auto r = runPrism({"compile", "--no-cache", "--json", "-j", "2", kTutorial, "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto out1 = nlohmann::json::parse(r.out);
  EXPECT_EQ(out1["formatVersion"], 1);
  ASSERT_EQ(out1["shaders"].size(), 1u);
  const auto stats = out1["shaders"][0];
  EXPECT_EQ(stats["variants"], 7);
  EXPECT_EQ(stats["stagePrograms"], 14);
  EXPECT_EQ(stats["compiled"], stats["uniqueStagePrograms"]);
  EXPECT_EQ(stats["cacheHits"], 0);
  EXPECT_EQ(stats["upToDate"], false);
  const std::string manifest = out + "/My First Lighting Shader.manifest.json";
  r = runPrism({"reflect", "--json", manifest});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto all = nlohmann::json::parse(r.out);
  EXPECT_EQ(all["formatVersion"], 1);
  EXPECT_EQ(all["file"], manifest);
  EXPECT_EQ(all["blobs"].size(), stats["blobs"].get<size_t>());
  const auto variant = nlohmann::json::parse(readFileOrEmpty(manifest))["passes"][0]["variants"][0];
  const auto blob = variant["vertex"];
  // Each blob names its hash and the variants that use it.
  bool found = false;
  for (const auto& entry : all["blobs"]) {
    if (entry["hash"] != blob) continue;
    found = true;
    EXPECT_EQ(entry["file"], "blobs/" + blob.get<std::string>() + ".spv");
    EXPECT_EQ(entry["stage"], "vertex");
    EXPECT_EQ(entry["entryPoint"], "MyVertexProgram");
    EXPECT_NE(std::find(entry["usedBy"].begin(), entry["usedBy"].end(),
                        nlohmann::json{{"pass", 0}, {"keywords", variant["keywords"]}}),
              entry["usedBy"].end())
        << entry["usedBy"];
    EXPECT_TRUE(entry["reflection"].is_object());
  }
  EXPECT_TRUE(found);
  const std::string spv = out + "/blobs/" + blob.get<std::string>() + ".spv";
  r = runPrism({"reflect", "--json", spv});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto single = nlohmann::json::parse(r.out);
  ASSERT_EQ(single["blobs"].size(), 1u);
  EXPECT_EQ(single["blobs"][0]["hash"], blob);  // the SHA-256 of the file, as the manifest names it
  EXPECT_EQ(single["blobs"][0]["usedBy"], nlohmann::json::array());
  r = runPrism({"reflect", spv});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("(vertex, MyVertexProgram)"), std::string::npos);
  EXPECT_NE(r.out.find("uniform buffer $Global  set 0 binding 0"), std::string::npos);
  writeFile(out + "/odd.spv", "not spirv at all!!!");
  r = runPrism({"reflect", out + "/odd.spv"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, out + "/odd.spv: error: not a SPIR-V module: its size is not a whole number of 32-bit words\n");
  writeFile(out + "/bad.spv", "not spirv at all!!!!");
  r = runPrism({"reflect", out + "/bad.spv"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.find(out + "/bad.spv: error: SPIRV-Cross could not read the module:"), 0u) << r.err;
  writeFile(out + "/bad.json", "{\"passes\": 3}");
  r = runPrism({"reflect", out + "/bad.json"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, out + "/bad.json: error: /format: not a Prism manifest (expected \"prism-manifest\")\n");
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace prism::test

namespace prism::test {
namespace {

const std::string kSpotScene = "tests/fixtures/render/spot-needs-missing-variant.scene.json";

TEST(CliRender, AMissingVariantIsAnErrorUnlessFallbackIsAllowed) {
  const std::string out = std::filesystem::temp_directory_path() / "prism-cli-render.png";
  std::filesystem::remove(out);
  auto r = runPrism({"render", kSpotScene, "-o", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, kSpotScene + ": error: shader 'Tests/Render/Directional and point only', pass 1 (ForwardAdd): no "
                                "variant for SPOT (--allow-fallback would draw DIRECTIONAL)\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  // A failed render --json still prints its object, with the diagnostics.
  r = runPrism({"render", kSpotScene, "-o", out, "--json"});
  EXPECT_EQ(r.exitCode, 1);
  const auto failed = nlohmann::json::parse(r.out);
  EXPECT_EQ(failed["formatVersion"], 1);
  EXPECT_EQ(failed["succeeded"], false);
  ASSERT_EQ(failed["diagnostics"].size(), 1u);
  EXPECT_EQ(failed["diagnostics"][0]["file"], kSpotScene);
  EXPECT_FALSE(failed.contains("drawCalls"));
  r = runPrism({"render", kSpotScene, "-o", out, "--json", "--allow-fallback"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto stats = nlohmann::json::parse(r.out);
  EXPECT_EQ(stats["formatVersion"], 1);
  EXPECT_EQ(stats["succeeded"], true);
  EXPECT_EQ(stats["drawCalls"], 2);
  EXPECT_EQ(stats["fallbacks"], nlohmann::json::array({"shader 'Tests/Render/Directional and point only', pass 1 "
                                                       "(ForwardAdd): no variant for SPOT; drew DIRECTIONAL"}));
  EXPECT_TRUE(std::filesystem::exists(out));
  std::filesystem::remove(out);
}

// As render --json, a failed reflect --json and validate --json print their
// object, of the same shape as on success, with the diagnostics.
TEST(Cli, FailedReflectAndValidateJsonKeepTheirShape) {
  auto r = runPrism({"reflect", "--json", "no/such.manifest.json"});
  EXPECT_EQ(r.exitCode, 1);
  auto j = nlohmann::ordered_json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"formatVersion", "file", "blobs", "diagnostics"}));
  EXPECT_EQ(j["blobs"], nlohmann::ordered_json::array());
  ASSERT_EQ(j["diagnostics"].size(), 1u);
  EXPECT_EQ(j["diagnostics"][0]["message"], "cannot open file: No such file or directory");

  r = runPrism({"validate", "--json", "no/such.shader"});
  EXPECT_EQ(r.exitCode, 1);
  j = nlohmann::ordered_json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  keys.clear();
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"formatVersion", "passed", "thresholdSteps", "cases", "skipped", "diagnostics"}));
  EXPECT_EQ(j["passed"], false);
  EXPECT_EQ(j["cases"], nlohmann::ordered_json::array());
  ASSERT_EQ(j["diagnostics"].size(), 1u);
  EXPECT_EQ(j["diagnostics"][0]["file"], "no/such.shader");
}

TEST(CliRender, BadScenesNameTheJsonPath) {
  const auto r = runPrism({"render", "tests/fixtures/render/bad.scene.json", "-o", "/tmp/never.png"});
  EXPECT_EQ(r.exitCode, 1);
  const std::string f = "tests/fixtures/render/bad.scene.json";
  EXPECT_EQ(r.err, f + ": warning: /colour: unknown key, ignored\n" + f +
                       ": error: /image/height: expected a whole number\n" + f +
                       ": error: /objects/0/mesh: unknown primitive 'teapot' (sphere, cube, plane, quad)\n" + f +
                       ": error: /lights/0/type: unknown light type 'area' (directional, point, spot)\n" + f +
                       ": error: /lights/0/range: must be between 1e-30 and 1e+30, got -1\n");
  writeFile("/tmp/prism-broken.scene.json", "{\n  \"image\": {,\n}");
  const auto broken = runPrism({"render", "/tmp/prism-broken.scene.json", "-o", "/tmp/never.png"});
  EXPECT_EQ(broken.exitCode, 1);
  EXPECT_EQ(broken.err.find("/tmp/prism-broken.scene.json:2:13: error: invalid JSON: syntax error"), 0u) << broken.err;
}

TEST(CliRender, UnknownDeviceAndUsage) {
  auto r = runPrism({"render", kSpotScene, "-o", "/tmp/never.png", "--allow-fallback", "--device", "no-such-gpu"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("'no-such-gpu' not found; devices: 0: llvmpipe"), std::string::npos) << r.err;
  r = runPrism({"render", kSpotScene});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')), "prism render: no output file: give -o OUT.png");
  r = runPrism({"render", "--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out.find("usage: prism render"), 0u);
}

TEST(CliRender, FrameDebuggerWritesOneImagePerDrawAndTheDrawList) {
  const std::string dir = std::filesystem::temp_directory_path() / "prism-frame-debug";
  std::filesystem::remove_all(dir);
  const auto r = runPrism({"render", "examples/scenes/batching-two-lights.scene.json", "-o", dir + "/final.png",
                           "--frame-debug", dir});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto list = nlohmann::json::parse(readFileOrEmpty(dir + "/draws.json"));
  EXPECT_EQ(list["formatVersion"], 1);
  const auto draws = list["draws"];
  ASSERT_EQ(draws.size(), 12u);
  EXPECT_EQ(draws[0]["lightMode"], "ForwardBase");
  EXPECT_EQ(draws[0]["blend"], "Off");
  EXPECT_EQ(draws[0]["light"], "Main Light");
  EXPECT_EQ(draws[1]["lightMode"], "ForwardAdd");
  EXPECT_EQ(draws[1]["keywords"], nlohmann::json::array({"DIRECTIONAL"}));
  EXPECT_EQ(draws[1]["blend"], "One One");
  EXPECT_EQ(draws[1]["zWrite"], "Off");
  EXPECT_EQ(draws[1]["light"], "Second Light");
  // The full state, the uniforms and the textures of each draw.
  for (const auto& draw : draws) {
    EXPECT_EQ(draw["zTest"], "LEqual");
    EXPECT_EQ(draw["cull"], "Back");
    EXPECT_EQ(draw["colorMask"], "RGBA");
    EXPECT_TRUE(draw.contains("queue"));
    EXPECT_TRUE(draw["uniforms"].is_object());
    EXPECT_EQ(draw["uniforms"]["unity_ObjectToWorld"].size(), 16u) << draw["uniforms"];
    EXPECT_TRUE(draw["textures"].is_object());
  }
  EXPECT_EQ(draws[1]["uniforms"]["_WorldSpaceLightPos0"].size(), 4u);
  // Zero-padded, so that the files sort in draw order.
  for (size_t i = 0; i < 12; ++i) {
    const std::string name = std::string("draw-00") + (i < 10 ? "0" : "") + std::to_string(i) + ".png";
    EXPECT_EQ(draws[i]["image"], name);
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + name)) << name;
    const std::string changed = name.substr(0, name.size() - 4) + ".changed.png";
    EXPECT_EQ(draws[i]["changedPixels"], changed);
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + changed)) << changed;
    const std::string depth = name.substr(0, name.size() - 4) + ".depth.png";
    EXPECT_EQ(draws[i]["depth"], depth);
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + depth)) << depth;
  }
  // The last step is the finished frame; the first shows one object only.
  EXPECT_EQ(readFileOrEmpty(dir + "/draw-0011.png"), readFileOrEmpty(dir + "/final.png"));
  EXPECT_NE(readFileOrEmpty(dir + "/draw-0000.png"), readFileOrEmpty(dir + "/final.png"));
  // The first draw's changed pixels: its object in magenta over the dimmed target before it.
  DiagnosticList diagnostics;
  const auto changed = scene::loadPng(dir + "/draw-0000.changed.png", diagnostics);
  const auto after = scene::loadPng(dir + "/draw-0000.png", diagnostics);
  ASSERT_TRUE(changed && after);
  size_t marked = 0, dimmed = 0;
  for (int y = 0; y < changed->height; ++y)
    for (int x = 0; x < changed->width; ++x) {
      const scene::Vec4 c = changed->at(x, y), a = after->at(x, y);
      const bool magenta = c.x > 0.55 && c.z > 0.55 && c.y < 0.45;
      marked += magenta;
      // An unmarked pixel is the target as it was, at a third: never brighter than after the draw.
      if (!magenta && c.x <= a.x / 3 + 0.01 && c.y <= a.y / 3 + 0.01) ++dimmed;
    }
  EXPECT_GT(marked, 0u);
  EXPECT_EQ(marked + dimmed, static_cast<size_t>(changed->width) * changed->height);
  // The depth buffer after the first draw: every pixel it drew has a depth
  // (ZWrite On), the far plane is black; after the last, more objects have one.
  const auto firstDepth = scene::loadPng(dir + "/draw-0000.depth.png", diagnostics);
  const auto lastDepth = scene::loadPng(dir + "/draw-0011.depth.png", diagnostics);
  ASSERT_TRUE(firstDepth && lastDepth);
  ASSERT_EQ(firstDepth->width, changed->width);
  size_t firstDrawn = 0, lastDrawn = 0, markedWithDepth = 0;
  bool white = false;
  for (int y = 0; y < changed->height; ++y)
    for (int x = 0; x < changed->width; ++x) {
      const scene::Vec4 c = changed->at(x, y), d = firstDepth->at(x, y);
      EXPECT_EQ(d.x, d.y);
      const bool drawn = d.x > 0;
      firstDrawn += drawn;
      lastDrawn += lastDepth->at(x, y).x > 0;
      white = white || lastDepth->at(x, y).x == 1.0;
      if (c.x > 0.55 && c.z > 0.55 && c.y < 0.45) markedWithDepth += drawn;
    }
  EXPECT_EQ(markedWithDepth, marked);
  EXPECT_GT(firstDrawn, 0u);
  EXPECT_GT(lastDrawn, firstDrawn);
  EXPECT_TRUE(white);  // the nearest pixel of the frame
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace prism::test

namespace prism::test {
namespace {

TEST(CliRender, PointCookieFromSixFacesEqualsTheCross) {
  const std::string a = std::filesystem::temp_directory_path() / "prism-cookie-cross.png";
  const std::string b = std::filesystem::temp_directory_path() / "prism-cookie-faces.png";
  ASSERT_EQ(runPrism({"render", "examples/scenes/point-cookie.scene.json", "-o", a}).exitCode, 0);
  ASSERT_EQ(runPrism({"render", "examples/scenes/point-cookie-faces.scene.json", "-o", b}).exitCode, 0);
  EXPECT_FALSE(readFileOrEmpty(a).empty());
  EXPECT_EQ(readFileOrEmpty(a), readFileOrEmpty(b));
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

}  // namespace
}  // namespace prism::test

namespace prism::test {
namespace {

const std::string kTutorialShader = "examples/tutorial/My First Lighting Shader.shader";

TEST(CliCollect, UsageAndBadScenes) {
  auto r = runPrism({"collect"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')), "prism collect: no scene files");
  r = runPrism({"collect", "examples/scenes/spotlight.scene.json"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')), "prism collect: no output file: give -o COLLECTION.json");
  r = runPrism({"collect", "--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out.find("usage: prism collect"), 0u);
  const std::string out = std::filesystem::temp_directory_path() / "prism-cli-bad.collection.json";
  std::filesystem::remove(out);
  r = runPrism({"collect", "tests/fixtures/render/bad.scene.json", "-o", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("tests/fixtures/render/bad.scene.json: error: /image/height: expected a whole number"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliCompile, ACollectionStripsAndABadOneIsAnError) {
  const std::string dir = std::filesystem::temp_directory_path() / "prism-cli-stripped";
  std::filesystem::remove_all(dir);
  auto r = runPrism({"compile", kTutorialShader, "-o", dir, "--no-cache", "--collection",
                     "tests/fixtures/collections/bad.collection.json"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, "tests/fixtures/collections/bad.collection.json: error: /shaders/0/variants/0/keywords: expected an "
                   "array of strings\n");
  EXPECT_FALSE(std::filesystem::exists(dir));

  const std::string collection = std::filesystem::temp_directory_path() / "prism-cli-spot.collection.json";
  ASSERT_EQ(runPrism({"collect", "examples/scenes/spotlight.scene.json", "-o", collection}).exitCode, 0);
  r = runPrism({"compile", kTutorialShader, "-o", dir, "--no-cache", "--collection", collection, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto stats = nlohmann::json::parse(r.out)["shaders"][0];
  EXPECT_EQ(stats["variants"], 2);
  EXPECT_EQ(stats["strippedVariants"], 5);
  std::ifstream in(dir + "/My First Lighting Shader.manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest["passes"][0]["strippedVariants"], 1);
  EXPECT_EQ(manifest["passes"][1]["strippedVariants"], 4);
  EXPECT_EQ(manifest["passes"][1]["variants"].size(), 1u);
  EXPECT_EQ(manifest["passes"][1]["variants"][0]["keywords"], nlohmann::json::array({"SPOT"}));
  // The stripped manifest draws the spotlight scene strictly, and refuses the point light scene.
  const std::string png = std::filesystem::temp_directory_path() / "prism-cli-stripped.png";
  r = runPrism({"render", "examples/scenes/spotlight.scene.json", "--manifest", dir, "-o", png});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  r = runPrism({"render", "examples/scenes/point-light.scene.json", "--manifest", dir, "-o", png});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, "examples/scenes/point-light.scene.json: error: shader 'Custom/My First Lighting Shader', pass 1 "
                   "(ForwardAdd): no variant for POINT (--allow-fallback would draw SPOT)\n");
  std::filesystem::remove_all(dir);
  std::filesystem::remove(png);
  std::filesystem::remove(collection);
}

}  // namespace
}  // namespace prism::test

namespace prism::test {
namespace {

// A pass too large to expand compiles from a collection: only the collected
// variants are made, and the rest are counted from the product.
TEST(CliCompile, AShaderTooLargeToExpandCompilesFromItsCollection) {
  const std::string shader = "tests/fixtures/collections/huge.shader";
  const std::string dir = std::filesystem::temp_directory_path() / "prism-cli-huge";
  const std::string collection = std::filesystem::temp_directory_path() / "prism-cli-huge.collection.json";
  std::filesystem::remove_all(dir);
  auto r = runPrism({"compile", shader, "-o", dir, "--no-cache"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            shader + ":20:4: error: pass has 262144 variants (2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x 2 x "
                     "2 x 2 x 2 x 2), above the limit of 65536 (raise it with --max-variants)");
  r = runPrism({"collect", "tests/fixtures/collections/huge.scene.json", "-o", collection, "--max-variants", "300000"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = runPrism({"compile", shader, "-o", dir, "--no-cache", "--collection", collection, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto stats = nlohmann::json::parse(r.out)["shaders"][0];
  EXPECT_EQ(stats["variants"], 3);
  EXPECT_EQ(stats["strippedVariants"], 262144 + 5 - 3);
  r = runPrism({"render", "tests/fixtures/collections/huge.scene.json", "--manifest", dir, "-o", dir + "/huge.png"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  std::filesystem::remove_all(dir);
  std::filesystem::remove(collection);
}

}  // namespace
}  // namespace prism::test

namespace prism::test {
namespace {

// A device or a folder named as an input is refused at once, with the reason,
// instead of reading without end or reporting nonsense.
TEST(Cli, DevicesAndFoldersAsInputsAreRefusedWithTheReason) {
  struct Case {
    std::vector<std::string> args;
    std::string error;
  };
  const std::vector<Case> cases = {
      {{"variants", "/dev/zero"}, "/dev/zero: error: is not a regular file"},
      {{"reflect", "/dev/zero"}, "/dev/zero: error: is not a regular file"},
      {{"variants", "--shortcuts", "/dev/zero", std::string(sourceDir()) + "/" + kTutorial},
       "/dev/zero: error: is not a regular file"},
      {{"reflect", std::string(sourceDir()) + "/examples"}, std::string(sourceDir()) + "/examples: error: is a directory"},
      {{"variants", std::string(sourceDir()) + "/examples"}, std::string(sourceDir()) + "/examples: error: is a directory"},
      {{"compile", "--no-cache", std::string(sourceDir()) + "/examples", "-o", "/tmp/prism-never"},
       std::string(sourceDir()) + "/examples: error: is a directory"},
      {{"render", std::string(sourceDir()) + "/examples", "-o", "/tmp/prism-never.png"},
       std::string(sourceDir()) + "/examples: error: is a directory"},
      {{"compile", "--no-cache", "no/such.shader", "-o", "/tmp/prism-never"},
       "no/such.shader: error: cannot open file: No such file or directory"},
      {{"collect", std::string(sourceDir()) + "/examples", "-o", "/tmp/prism-never.json"},
       std::string(sourceDir()) + "/examples: error: is a directory"},
      {{"embed", std::string(sourceDir()) + "/examples", "-o", "/tmp/prism-never.cpp", "--function", "f"},
       std::string(sourceDir()) + "/examples: error: is a directory"},
      {{"reflect", "no/such.manifest.json"}, "no/such.manifest.json: error: cannot open file: No such file or directory"},
      {{"render", "no/such.scene.json", "-o", "/tmp/prism-never.png"},
       "no/such.scene.json: error: cannot open file: No such file or directory"},
      {{"validate", "no/such.shader"}, "no/such.shader: error: cannot open file: No such file or directory"},
      {{"compile", "--no-cache", "--collection", std::string(sourceDir()) + "/examples", std::string(sourceDir()) + "/" + kTutorial,
        "-o", "/tmp/prism-never"},
       std::string(sourceDir()) + "/examples: error: is a directory"},
  };
  for (const Case& c : cases) {
    const auto r = runPrism(c.args);
    EXPECT_EQ(r.exitCode, 1) << c.args[0] << " " << c.args[1];
    EXPECT_NE(r.err.find(c.error), std::string::npos) << r.err;
  }
}

// What an input names may be a device, a FIFO or a folder too: a scene's OBJ
// or texture, a shader's include, the manifest itself. Each is refused with
// its reason, never read without end, blocked on or called missing.
TEST(Cli, DevicesAndFoldersNamedByInputsAreRefusedWithTheReason) {
  namespace fs = std::filesystem;
  TempDir dir;
  const std::string d = dir.str();
  fs::create_directories(d + "/meshes");
  fs::create_directories(d + "/textures");
  fs::create_directories(d + "/Folder.cginc");
  ASSERT_EQ(mkfifo((d + "/fifo.manifest.json").c_str(), 0600), 0);
  const std::string shader = std::string(sourceDir()) + "/tests/fixtures/compile/fragment-only-keyword.shader";
  auto scene = [&](const std::string& name, const std::string& object) {
    writeFile(d + "/" + name, R"({"image": {"width": 16, "height": 16}, "objects": [)" + object + "]}");
    return d + "/" + name;
  };
  std::string included = readFileOrEmpty(shader);
  included.replace(included.find("\t\t\tfloat4 _Color;"), 0, "\t\t\t#include \"Folder.cginc\"\n");
  writeFile(d + "/includes.shader", included);
  struct Case {
    std::vector<std::string> args;
    std::string error;
  };
  const std::vector<Case> cases = {
      {{"render", scene("zero.scene.json", R"({"mesh": {"obj": "/dev/zero"}, "material": {"shader": ")" + shader + "\"}}"),
        "-o", d + "/a.png"},
       "/dev/zero: error: is not a regular file"},
      {{"render", scene("dir.scene.json", R"({"mesh": {"obj": "meshes"}, "material": {"shader": ")" + shader + "\"}}"), "-o",
        d + "/b.png"},
       d + "/meshes: error: is a directory"},
      {{"render",
        scene("tex.scene.json", R"({"mesh": "cube", "material": {"shader": ")" + std::string(sourceDir()) + "/" + kTutorial + "\","
                                R"( "properties": {"_MainTex": "textures"}}})"),
        "-o", d + "/c.png", "-I", "examples/tutorial"},
       d + "/textures: error: is a directory"},
      {{"compile", "--no-cache", d + "/includes.shader", "-o", d + "/out"},
       "cannot read include '" + d + "/Folder.cginc': is a directory"},
      {{"reflect", d + "/fifo.manifest.json"}, d + "/fifo.manifest.json: error: is not a regular file"},
  };
  for (const Case& c : cases) {
    const auto r = runPrism(c.args);
    EXPECT_EQ(r.exitCode, 1) << c.args[0] << " " << c.args[1] << ": " << r.err;
    EXPECT_NE(r.err.find(c.error), std::string::npos) << c.error << "\n" << r.err;
    EXPECT_EQ(r.err.find("cannot find include"), std::string::npos) << r.err;
  }
  const auto r = runPrism({"variants", d + "/includes.shader"});
  EXPECT_NE(r.err.find("warning: cannot read include '" + d + "/Folder.cginc': is a directory; its pragmas are not counted"),
            std::string::npos)
      << r.err;
}

// Case names are the report's file names: variants that differ only in
// material keywords, and two scene files of one name in different folders,
// each get images of their own instead of overwriting another's.
TEST(CliValidate, CaseNamesAreUniqueSoNoImageOverwritesAnother) {
  namespace fs = std::filesystem;
  TempDir dir;
  const std::string d = dir.str();
  writeFile(d + "/Mat.shader", R"(Shader "Tests/Material keywords" {
  SubShader { Pass {
    Tags { "LightMode" = "ForwardBase" }
    CGPROGRAM
    #pragma vertex vert
    #pragma fragment frag
    #pragma shader_feature _ MAT_A
    #pragma shader_feature _ MAT_B
    float4 vert (float4 p : POSITION) : SV_POSITION { return p; }
    float4 frag () : SV_TARGET {
    #if defined(MAT_A)
      return float4(1, 0, 0, 1);
    #elif defined(MAT_B)
      return float4(0, 1, 0, 1);
    #endif
      return float4(0, 0, 1, 1);
    }
    ENDCG
  } }
})");
  auto countImages = [](const std::string& folder) {
    size_t n = 0;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
      n += entry.path().extension() == ".png" && entry.path().string().find("/work/") == std::string::npos;
    return n;
  };
  auto r = runPrism({"validate", "--model", "none", "--size", "16x16", "--color-space", "gamma", "--json", d + "/Mat.shader",
                     "-o", d + "/report"});
  auto report = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << r.out << r.err;
  std::set<std::string> names;
  for (const auto& c : report["cases"]) names.insert(c["name"].get<std::string>());
  EXPECT_EQ(report["cases"].size(), 4u) << r.out;
  EXPECT_EQ(names.size(), report["cases"].size()) << r.out;
  EXPECT_EQ(countImages(d + "/report"), 3 * names.size());

  for (const char* folder : {"/a", "/b"}) {
    fs::create_directories(d + folder);
    writeFile(d + folder + "/x.scene.json", R"({"image": {"width": 16, "height": 16},
      "objects": [{"mesh": "cube", "material": {"shader": "../Mat.shader", "keywords": ["MAT_A"]}}]})");
  }
  r = runPrism({"validate", "--model", "none", "--json", "--scene", d + "/a/x.scene.json", "--scene", d + "/b/x.scene.json",
                "-o", d + "/scenes"});
  report = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << r.out << r.err;
  ASSERT_EQ(report["cases"].size(), 2u) << r.out;
  EXPECT_EQ(report["cases"][0]["name"], "x-gamma");
  EXPECT_EQ(report["cases"][1]["name"], "x-gamma-2");
  EXPECT_EQ(countImages(d + "/scenes"), 6u);
}

// `-o -` writes the one output file to standard output; where the output is a
// folder it is a usage error, not a folder named "-".
TEST(Cli, DashAsOutputIsStandardOutput) {
  TempDir dir;
  const std::string scene = "examples/scenes/spotlight.scene.json";
  const std::string file = dir.str() + "/spot.collection.json";
  ASSERT_EQ(runPrism({"collect", scene, "-o", file}).exitCode, 0);
  auto r = runPrism({"collect", scene, "-o", "-"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, readFileOrEmpty(file));
  EXPECT_FALSE(std::filesystem::exists(std::string(sourceDir()) + "/-"));

  const std::string out = dir.str() + "/out";
  ASSERT_EQ(runPrism({"compile", "--no-cache", kTutorial, "-o", out}).exitCode, 0);
  const std::string manifest = out + "/My First Lighting Shader.manifest.json";
  ASSERT_EQ(runPrism({"embed", manifest, "-o", dir.str() + "/s.cpp", "--function", "f"}).exitCode, 0);
  r = runPrism({"embed", manifest, "-o", "-", "--function", "f"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, readFileOrEmpty(dir.str() + "/s.cpp"));

  r = runPrism({"compile", kTutorial, "-o", "-"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "prism compile: -o - is not possible: compile writes a folder (a manifest and its blobs)");
  EXPECT_FALSE(std::filesystem::exists(std::string(sourceDir()) + "/-"));
}

// Where `-` cannot be standard input or output (a folder, a file whose name
// names what is written, a second output), it is a usage error saying why,
// the same shape in every command, and nothing named "-" is created.
TEST(Cli, DashWhereItCannotBeStandardInputOrOutputIsAUsageError) {
  TempDir dir;
  const std::string out = dir.str() + "/out";
  ASSERT_EQ(runPrism({"compile", "--no-cache", "-q", kTutorial, "-o", out}).exitCode, 0);
  const std::string manifest = out + "/My First Lighting Shader.manifest.json";
  const std::string scene = "examples/scenes/spotlight.scene.json";
  struct Case {
    std::vector<std::string> args;
    std::string error;
  };
  const std::vector<Case> cases = {
      {{"compile", "-", "-o", out}, "prism compile: - (standard input) is not possible: compile names each manifest after its shader file"},
      {{"compile", kTutorial, "-o", out, "--depfile", "-"},
       "prism compile: --depfile - is not possible: compile prints its summary on standard output"},
      {{"compile", kTutorial, "-o", out, "--cache", "-"}, "prism compile: --cache - is not possible: it names a folder"},
      {{"embed", "-", "-o", dir.str() + "/s.cpp", "--function", "f"},
       "prism embed: - (standard input) is not possible: embed reads each manifest's blobs from the manifest's folder"},
      {{"embed", manifest, "-o", "-", "--header", "-", "--function", "f"},
       "prism embed: -o - and --header - cannot both be standard output"},
      {{"validate", "-"},
       "prism validate: - (standard input) is not possible: validate needs a .shader file, a manifest or a folder of manifests"},
      {{"validate", kTutorial, "-o", "-"},
       "prism validate: -o - is not possible: validate writes a folder (report.md, report.html and the pictures)"},
      {{"validate", "--scene", "-"},
       "prism validate: --scene - is not possible: validate names its cases and finds golden images by the scene's file"},
      {{"render", scene, "-o", dir.str() + "/a.png", "--frame-debug", "-"},
       "prism render: --frame-debug - is not possible: it names a folder"},
      {{"render", scene, "-o", dir.str() + "/a.png", "--manifest", "-"}, "prism render: --manifest - is not possible: it names a folder"},
      {{"collect", "-", "-", "-o", "-"}, "prism collect: standard input (-) can be read once"},
      {{"generate", "-", "-"}, "prism generate: expected one input file"},
  };
  for (const Case& c : cases) {
    const auto r = runPrism(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args[0] << ": " << r.err;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), c.error);
    EXPECT_EQ(r.out, "");
  }
  EXPECT_FALSE(std::filesystem::exists(std::string(sourceDir()) + "/-"));
}

// Standard output is checked as files are: each command that writes to it,
// with stdout on a full disk, exits 1 saying why (the reported case:
// `variants --json > file` on a full disk exited 0 with the JSON cut short).
TEST(Cli, StandardOutputOnAFullDiskIsAnErrorWithTheReason) {
  TempDir dir;
  const std::string shader = "tests/fixtures/compile/fragment-only-keyword.shader";
  const std::string out = dir.str() + "/out";
  ASSERT_EQ(runPrism({"compile", "--no-cache", shader, "-o", out}).exitCode, 0);
  const std::string manifest = out + "/fragment-only-keyword.manifest.json";
  const std::string scene = "examples/scenes/ambient-only.scene.json";
  const std::vector<std::vector<std::string>> commands = {
      {"variants", "--json", kTutorial},
      {"variants", kTutorial},
      {"--version"},
      {"--help"},
      {"help", "compile"},
      {"compile", "--no-cache", "--json", shader, "-o", dir.str() + "/again"},
      {"reflect", manifest},
      {"reflect", "--json", manifest},
      {"render", "--json", scene, "-o", dir.str() + "/a.png"},
      {"collect", scene, "-o", "-"},
      {"embed", manifest, "-o", "-", "--function", "f"},
      {"validate", manifest},
  };
  for (const auto& args : commands) {
    const auto r = runPrismWithStdoutTo("/dev/full", args);
    EXPECT_EQ(r.exitCode, 1) << args[0] << " " << args.back() << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write to standard output: No space left on device"), std::string::npos)
        << args[0] << " " << args.back() << ": " << r.err;
    // Said once, even where the command checks its own write.
    EXPECT_EQ(r.err.find("cannot write to standard output", r.err.find("cannot write to standard output") + 1),
              std::string::npos)
        << r.err;
  }
}

// A full disk is an error naming the reason, not a silent exit 0.
TEST(Cli, OutputsOnAFullDiskAreErrorsWithTheReason) {
  const std::string scene = std::string(sourceDir()) + "/examples/scenes/mixed-lights.scene.json";
  const std::string shader = std::string(sourceDir()) + "/tests/fixtures/compile/fragment-only-keyword.shader";
  TempDir dir;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"collect", scene, "-o", "/dev/full"}, {"render", scene, "-o", "/dev/full"},
        {"compile", "--no-cache", shader, "-o", dir.str(), "--depfile", "/dev/full"}}) {
    const auto r = runPrism(args);
    EXPECT_EQ(r.exitCode, 1) << args[0];
    EXPECT_NE(r.err.find("/dev/full: error: cannot write '/dev/full': No space left on device"), std::string::npos)
        << args[0] << ": " << r.err;
  }
}

}  // namespace
}  // namespace prism::test

namespace prism::test {
namespace {

// Two shaders with one file name in different folders would write one
// manifest: refused before anything is written, naming both.
TEST(Cli, ShadersWithTheSameFileNameInOneOutputFolderAreRefused) {
  TempDir dir;
  const std::string tutorial = readFileOrEmpty(std::string(sourceDir()) + "/" + kTutorial);
  ASSERT_FALSE(tutorial.empty());
  std::filesystem::create_directories(dir.str() + "/a");
  std::filesystem::create_directories(dir.str() + "/b");
  writeFile(dir.str() + "/a/X.shader", tutorial);
  writeFile(dir.str() + "/b/X.shader", tutorial);
  const std::string out = dir.str() + "/out";
  const auto r = runPrism({"compile", dir.str() + "/a/X.shader", dir.str() + "/b/X.shader", "-o", out, "--no-cache",
                           "-I", std::string(sourceDir()) + "/examples/tutorial"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, dir.str() + "/b/X.shader: error: writes the same " + out + "/X.manifest.json as " + dir.str() +
                       "/a/X.shader; compile them into different output folders\n");
  EXPECT_FALSE(std::filesystem::exists(out + "/X.manifest.json"));
}

}  // namespace
}  // namespace prism::test
