// `prism validate` end to end (label `validation`): every variant of the
// tutorial shader and every example scene must match the CPU reference off
// the silhouettes; a shader library with one formula changed, and a copy of
// the tutorial's lighting with changed math, must fail. Vulkan validation
// layers are on: a validation message fails a case.

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "example_scenes.h"
#include "prism/scene/png.h"
#include "run_command.h"
#include "unity_corpus.h"

namespace fs = std::filesystem;

namespace prism::test {
namespace {

const std::string kTutorial = "examples/tutorial/My First Lighting Shader.shader";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("prism-validation-test-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(p);
  return p;
}

nlohmann::json reportOf(const CommandResult& r) {
  EXPECT_EQ(r.err, "");
  return nlohmann::json::parse(r.out);
}

std::set<std::string> failingScenes(const nlohmann::json& report) {
  std::set<std::string> out;
  for (const auto& c : report["cases"])
    if (!c["passed"].get<bool>()) out.insert(c["scene"].get<std::string>());
  return out;
}

TEST(Validate, EveryTutorialVariantMatchesTheReferenceInBothColourSpaces) {
  const fs::path out = scratch("tutorial");
  const auto r = runPrism({"validate", kTutorial, "--json", "-o", out.string()});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json report = reportOf(r);
  EXPECT_TRUE(report["passed"].get<bool>());
  ASSERT_EQ(report["cases"].size(), 14u);  // 7 variants x gamma, linear
  std::set<std::pair<std::string, std::vector<std::string>>> variants;
  for (const auto& c : report["cases"]) {
    EXPECT_EQ(c["judgedBy"], "reference") << c["name"];
    EXPECT_LE(c["maxSteps"].get<double>(), report["thresholdSteps"].get<double>()) << c["name"];
    EXPECT_GT(c["coveredPixels"].get<size_t>(), 1000u) << c["name"];
    EXPECT_EQ(c["nonFinite"], 0) << c["name"];
    ASSERT_EQ(c["variants"].size(), 1u);
    variants.insert({c["colorSpace"].get<std::string>() + " " + c["variants"][0]["lightMode"].get<std::string>(),
                     c["variants"][0]["keywords"].get<std::vector<std::string>>()});
  }
  EXPECT_EQ(variants.size(), 14u);  // each variant once
  for (const char* file : {"report.md", "report.html"}) EXPECT_TRUE(fs::exists(out / file)) << file;
  for (const auto& c : report["cases"])
    for (const char* kind : {"gpu", "reference", "diff"})
      EXPECT_TRUE(fs::exists(out / c["images"][kind].get<std::string>())) << c["name"] << " " << kind;
  fs::remove_all(out);
}

TEST(Validate, AChangedShaderLibraryFormulaFails) {
  // Disney diffuse's fd90 = 0.5 + 2·lh²·p with lh not squared: a typo that
  // changes the image by a few 1/255 at most.
  const fs::path lib = scratch("shaderlib");
  fs::copy(fs::path(sourceDir()) / "shaderlib", lib, fs::copy_options::recursive);
  const fs::path brdf = lib / "UnityStandardBRDF.cginc";
  std::string text = readFileOrEmpty(brdf.string());
  const std::string formula = "float fd90 = 0.5 + 2.0 * lh * lh * perceptualRoughness;";
  const size_t at = text.find(formula);
  ASSERT_NE(at, std::string::npos) << "the formula moved; update this test";
  text.replace(at, formula.size(), "float fd90 = 0.5 + 2.0 * lh * perceptualRoughness;");
  writeFile(brdf.string(), text);

  setenv("PRISM_SHADERLIB", lib.c_str(), 1);
  const auto broken = runPrism({"validate", kTutorial, "--color-space", "gamma", "--json"});
  unsetenv("PRISM_SHADERLIB");
  EXPECT_EQ(broken.exitCode, 1);
  const nlohmann::json report = reportOf(broken);
  EXPECT_FALSE(report["passed"].get<bool>());
  const std::set<std::string> failing = failingScenes(report);
  EXPECT_TRUE(failing.count("forwardbase")) << broken.out;
  EXPECT_TRUE(failing.count("forwardadd-directional")) << broken.out;
  fs::remove_all(lib);
}

TEST(Validate, ACopyOfTheTutorialWithChangedLightingMathFails) {
  const auto r = runPrism({"validate", "tests/fixtures/validation/Changed Light Direction.shader", "--color-space",
                           "gamma", "--json"});
  EXPECT_EQ(r.exitCode, 1);
  const nlohmann::json report = reportOf(r);
  // Only the variants whose light direction the change breaks.
  EXPECT_EQ(failingScenes(report),
            (std::set<std::string>{"forwardadd-point", "forwardadd-point-cookie", "forwardadd-spot"}));
}

// The ForwardBase and ForwardAdd passes of a BlinnPhong surface shader,
// written out as the surface shader compiler generates them, against the
// bundled Lighting.cginc: every variant matches the BlinnPhong reference,
// and the Lambert reference (no specular) fails them.
TEST(Validate, GeneratedBlinnPhongPassesMatchTheBlinnPhongReference) {
  const std::string shader = "tests/fixtures/validation/Generated BlinnPhong.shader";
  const auto r = runPrism({"validate", shader, "--model", "blinn-phong", "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json report = reportOf(r);
  ASSERT_EQ(report["cases"].size(), 14u);  // 2 ForwardBase + 5 ForwardAdd variants, gamma and linear
  for (const auto& c : report["cases"]) {
    EXPECT_EQ(c["judgedBy"], "reference") << c["name"];
    EXPECT_TRUE(c["passed"].get<bool>()) << c["name"] << ": " << c["failures"].dump();
  }
  const auto lambert = runPrism({"validate", shader, "--model", "lambert", "--color-space", "gamma", "--json"});
  EXPECT_EQ(lambert.exitCode, 1);
  EXPECT_EQ(failingScenes(reportOf(lambert)).size(), 7u) << lambert.out;
}

TEST(Validate, AShaderOutsideTheStandardModelGetsRenderChecks) {
  const auto r = runPrism({"validate", "tests/fixtures/validation/Unlit Tint.shader", "--color-space", "gamma", "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json report = reportOf(r);
  ASSERT_EQ(report["cases"].size(), 1u);
  EXPECT_EQ(report["cases"][0]["judgedBy"], "render checks");
  // Not judged by the reference, so no numbers against it.
  EXPECT_TRUE(report["cases"][0]["maxSteps"].is_null()) << report["cases"][0];
  EXPECT_TRUE(report["cases"][0]["psnr"].is_null()) << report["cases"][0];
  // It is not the standard model: forcing that model on it fails.
  const auto forced = runPrism({"validate", "tests/fixtures/validation/Unlit Tint.shader", "--color-space", "gamma",
                                "--model", "standard"});
  EXPECT_EQ(forced.exitCode, 1);
}

TEST(Validate, UsageAndInputErrors) {
  EXPECT_EQ(runPrism({"validate"}).exitCode, 2);
  EXPECT_EQ(runPrism({"validate", kTutorial, "--model", "phong"}).exitCode, 2);
  EXPECT_EQ(runPrism({"validate", kTutorial, "--size", "big"}).exitCode, 2);
  EXPECT_EQ(runPrism({"validate", kTutorial, "--threshold", "-1"}).exitCode, 2);
  const auto help = runPrism({"validate", "--help"});
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("usage: prism validate"), std::string::npos);

  const auto missing = runPrism({"validate", "no/such.shader"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("no/such.shader: error: cannot open file"), std::string::npos) << missing.err;
  const auto wrongKind = runPrism({"validate", "README.md"});
  EXPECT_EQ(wrongKind.exitCode, 1);
  EXPECT_NE(wrongKind.err.find("README.md: error: expected a .shader file"), std::string::npos) << wrongKind.err;
  const auto badScene = runPrism({"validate", "--scene", "tests/fixtures/render/bad.scene.json"});
  EXPECT_EQ(badScene.exitCode, 1);
  EXPECT_NE(badScene.err.find("bad.scene.json: error: /"), std::string::npos) << badScene.err;
  // A built-in shader by name needs the folder it is found in.
  const auto unnamed = runPrism({"validate", "--scene", "examples/scenes/unlit-color.scene.json"});
  EXPECT_EQ(unnamed.exitCode, 1);
  EXPECT_NE(unnamed.err.find("examples/scenes/unlit-color.scene.json: error: /objects/0/material/shader: "
                             "'unity:Unlit/Color' needs Unity's built-in shaders: give --unity-shaders DIR"),
            std::string::npos)
      << unnamed.err;
  EXPECT_EQ(runPrism({"validate", kTutorial, "--model", "blinn-phong", "--unity-shaders"}).exitCode, 2);
}

// The colour "Keyword Colours.shader" draws for a variant: one bit of a channel per keyword.
std::array<int, 3> keywordColour(const std::vector<std::string>& keywords) {
  double c[3] = {0.1, 0.1, 0.1};
  const char* names[3] = {"RED", "GREEN", "BLUE"};
  for (const std::string& k : keywords)
    for (int i = 0; i < 3; ++i) {
      if (k == std::string(names[i]) + "_HIGH") c[i] += 0.5;
      if (k == std::string(names[i]) + "_LOW") c[i] += 0.25;
    }
  return {static_cast<int>(std::lround(c[0] * 255)), static_cast<int>(std::lround(c[1] * 255)),
          static_cast<int>(std::lround(c[2] * 255))};
}

// The colour most pixels of a picture have (the objects' flat colour; the sky is a gradient).
std::array<int, 3> commonestColour(const std::string& png) {
  DiagnosticList diagnostics;
  const auto image = scene::loadPng(png, diagnostics);
  EXPECT_TRUE(image) << png;
  std::map<std::array<int, 3>, int> counts;
  if (image)
    for (int y = 0; y < image->height; ++y)
      for (int x = 0; x < image->width; ++x) {
        const float* p = image->texel(x, y);
        ++counts[{static_cast<int>(std::lround(p[0] * 255)), static_cast<int>(std::lround(p[1] * 255)),
                  static_cast<int>(std::lround(p[2] * 255))}];
      }
  std::array<int, 3> best{-1, -1, -1};
  int most = 0;
  for (const auto& [colour, n] : counts)
    if (n > most) most = n, best = colour;
  return best;
}

TEST(Validate, EveryVariantOfAManyKeywordShaderHasItsOwnCaseAndPicture) {
  const fs::path out = scratch("keywords");
  const auto r = runPrism({"validate", "tests/fixtures/validation/Keyword Colours.shader", "--color-space", "gamma",
                           "--size", "48x48", "--json", "-o", out.string()});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json report = reportOf(r);
  ASSERT_EQ(report["cases"].size(), 64u);  // 2^6 variants
  const std::string html = readFileOrEmpty((out / "report.html").string());
  std::set<std::string> names, pictures;
  for (const auto& c : report["cases"]) {
    const std::string name = c["name"];
    EXPECT_TRUE(names.insert(name).second) << "two cases named " << name;
    const std::string gpu = c["images"]["gpu"];
    EXPECT_TRUE(pictures.insert(gpu).second) << "two cases show " << gpu;
    // The picture is this variant's: its colour is the one its keywords make.
    const auto keywords = c["variants"][0]["keywords"].get<std::vector<std::string>>();
    EXPECT_EQ(commonestColour((out / gpu).string()), keywordColour(keywords)) << name;
    // And the report's row for the case shows that picture.
    const size_t row = html.find("<tr id=\"" + name + "\">");
    ASSERT_NE(row, std::string::npos) << name;
    const std::string cells = html.substr(row, html.find("</tr>", row) - row);
    EXPECT_NE(cells.find("<a href=\"" + gpu + "\"><img src=\"" + gpu + "\""), std::string::npos) << cells;
  }
  fs::remove_all(out);
}

TEST(Validate, ShowsCasesDoneAndAnEtaOnATerminalOnly) {
  const std::vector<std::string> args = {"validate", "examples/tutorial/My First Lighting Shader.shader",
                                         "--color-space", "gamma", "--size", "32x32"};
  const auto terminal = runPrismWithTerminalStderr(args);
  ASSERT_EQ(terminal.exitCode, 0) << terminal.out << terminal.err;
  // The shader's compile first, on the same line, then the cases.
  const size_t compiling = terminal.err.find("\rcompiling, programs 1/");
  EXPECT_NE(compiling, std::string::npos) << terminal.err;
  EXPECT_LT(compiling, terminal.err.find("\rcases 1/7")) << terminal.err;
  for (int done = 1; done <= 7; ++done)
    EXPECT_NE(terminal.err.find("\rcases " + std::to_string(done) + "/7"), std::string::npos) << terminal.err;
  EXPECT_NE(terminal.err.find(", ETA "), std::string::npos) << terminal.err;
  EXPECT_EQ(terminal.err.find("cases 1/7, ETA"), std::string::npos) << "no ETA from the first case alone";
  // Erased before the results: the line ends in "clear to end of line".
  EXPECT_EQ(terminal.err.substr(terminal.err.size() - 4), "\r\033[K") << terminal.err;
  EXPECT_NE(terminal.out.find("validation passed"), std::string::npos);

  const auto piped = runPrism(args);
  EXPECT_EQ(piped.exitCode, 0);
  EXPECT_EQ(piped.err, "");
}

class ValidateScene : public testing::TestWithParam<std::string> {};

// Family scenes whose shaders no reference model covers (docs/VALIDATION.md,
// "The families"): render checks and their golden image judge them.
const std::set<std::string> kRenderChecksOnly = {"sprites-default", "ui-default", "skybox-procedural"};
// A custom lighting function is judged by the model whose formula it writes out
// (examples/surface/Surface Custom Lighting.shader is Lambert's); auto gives it render checks.
const std::map<std::string, std::string> kModelOf = {{"surface-custom-lighting", "lambert"}};

TEST_P(ValidateScene, MatchesTheReference) {
  const std::string name = fs::path(GetParam()).stem().stem().string();
  std::vector<std::string> args = {"validate", "--scene", GetParam(), "--json"};
  bool judged = true;
  if (usesUnityShaders(GetParam())) {
    // Unity's own shaders, judged by their families' models (prism validate --model auto).
    const auto unity = unityShadersArguments();
    if (!unity) GTEST_SKIP() << unityCorpusMissing();
    args.insert(args.end(), unity->begin(), unity->end());
    args.push_back("-w");  // the corpus' own warnings are not the scene's
    if (name.rfind("standard", 0) == 0)
      args.insert(args.end(), {"--collection", "tests/fixtures/collections/unity54-standard.collection.json",
                               "--collection", "examples/scenes/unity/skyboxes.collection.json"});
    judged = !kRenderChecksOnly.count(name);
  }
  if (const auto model = kModelOf.find(name); model != kModelOf.end())
    args.insert(args.end(), {"--model", model->second});
  const auto r = runPrism(args);
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json report = reportOf(r);
  ASSERT_EQ(report["cases"].size(), 1u);
  const auto& c = report["cases"][0];
  EXPECT_EQ(c["judgedBy"], judged ? "reference" : "render checks");
  EXPECT_TRUE(c["passed"].get<bool>()) << c["failures"].dump();
  EXPECT_FALSE(c["variants"].empty());
}

INSTANTIATE_TEST_SUITE_P(Examples, ValidateScene, testing::ValuesIn(exampleScenes()), sceneTestName);
INSTANTIATE_TEST_SUITE_P(UnityExamples, ValidateScene,
                         testing::ValuesIn(exampleScenes(".expected.png", "examples/scenes/unity")), sceneTestName);

}  // namespace
}  // namespace prism::test
