// `prism validate` end to end (label `validation`): every variant of the
// tutorial shader and every example scene must match the CPU reference off
// the silhouettes; a shader library with one formula changed, and a copy of
// the tutorial's lighting with changed math, must fail. Vulkan validation
// layers are on: a validation message fails a case.

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "example_scenes.h"
#include "run_command.h"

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

TEST(Validate, AShaderOutsideTheStandardModelGetsRenderChecks) {
  const auto r = runPrism({"validate", "tests/fixtures/validation/Unlit Tint.shader", "--color-space", "gamma", "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json report = reportOf(r);
  ASSERT_EQ(report["cases"].size(), 1u);
  EXPECT_EQ(report["cases"][0]["judgedBy"], "render checks");
  EXPECT_GT(report["cases"][0]["maxSteps"].get<double>(), 10.0);  // it is not the standard model, and not judged so
  // Forcing the standard model on it fails.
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
}


class ValidateScene : public testing::TestWithParam<std::string> {};

TEST_P(ValidateScene, MatchesTheReference) {
  const auto r = runPrism({"validate", "--scene", GetParam(), "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json report = reportOf(r);
  ASSERT_EQ(report["cases"].size(), 1u);
  const auto& c = report["cases"][0];
  EXPECT_EQ(c["judgedBy"], "reference");
  EXPECT_TRUE(c["passed"].get<bool>()) << c["failures"].dump();
  EXPECT_FALSE(c["variants"].empty());
}

INSTANTIATE_TEST_SUITE_P(Examples, ValidateScene, testing::ValuesIn(exampleScenes()), sceneTestName);

}  // namespace
}  // namespace prism::test
