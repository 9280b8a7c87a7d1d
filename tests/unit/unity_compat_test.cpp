// What Unity's code does that Prism did not take: a byte-order mark in any
// file and AlphaToMask. Fixtures in tests/fixtures/unity-compat/.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "prism/compiler/compile_pipeline.h"
#include "prism/runtime/renderer.h"
#include "prism/scene/scene.h"
#include "prism/tools/compiling_shader_provider.h"
#include "run_command.h"

namespace prism {
namespace {

const std::string kFixtures = "tests/fixtures/unity-compat/";

std::string source(const std::string& relative) { return std::string(test::sourceDir()) + "/" + relative; }

CompileOptions options() {
  CompileOptions o;
  o.includes.shaderlibDir = source("shaderlib");
  o.cacheDirectory = std::nullopt;
  o.jobs = 2;
  return o;
}

// Diagnostics as the CLI prints them, paths relative to the source tree.
std::vector<std::string> messages(const DiagnosticList& diagnostics) {
  std::vector<std::string> out;
  const std::string prefix = std::string(test::sourceDir()) + "/";
  for (const Diagnostic& d : diagnostics) {
    std::string text = formatDiagnostic(d);
    for (size_t at; (at = text.find(prefix)) != std::string::npos;) text.erase(at, prefix.size());
    out.push_back(text);
  }
  return out;
}

std::optional<CompiledShader> compileFixture(const std::string& name, DiagnosticList& diagnostics) {
  return compileShader(source(kFixtures + name), options(), diagnostics);
}

// The fixture fails to compile with exactly these messages, paths relative to the fixtures.
void expectCompileErrors(const std::string& name, const std::vector<std::string>& expected) {
  DiagnosticList diagnostics;
  EXPECT_FALSE(compileFixture(name, diagnostics)) << name;
  std::vector<std::string> relative;
  for (const std::string& message : messages(diagnostics))
    relative.push_back(message.rfind(kFixtures, 0) == 0 ? message.substr(kFixtures.size()) : message);
  EXPECT_EQ(relative, expected) << name;
}

std::optional<runtime::RenderResult> renderFixture(const std::string& sceneName, DiagnosticList& diagnostics) {
  tools::CompilingShaderProvider compiler(options());
  runtime::RendererOptions setup;
  setup.shaders.provider = &compiler;
  auto scene = scene::loadScene(source(kFixtures + sceneName), diagnostics);
  if (!scene) return std::nullopt;
  runtime::RenderOptions render;
  render.floatTarget = true;
  return runtime::renderScene(*scene, setup, render, diagnostics);
}

// ---- A UTF-8 byte-order mark -------------------------------------------------

TEST(UnityCompat, AByteOrderMarkMayStartTheShaderAndItsIncludes) {
  DiagnosticList diagnostics;
  EXPECT_TRUE(compileFixture("byte-order-mark.shader", diagnostics)) << testing::PrintToString(messages(diagnostics));
  EXPECT_EQ(messages(diagnostics), std::vector<std::string>{});
}

TEST(UnityCompat, ColumnsOnTheFirstLineCountFromAfterTheByteOrderMark) {
  expectCompileErrors("byte-order-mark-error.shader",
                      {"byte-order-mark-error.cginc:1:29: error: 'undefinedBomColor': unknown variable",
                       "byte-order-mark-error.shader:4:4: note: in the vertex stage of pass #0, variant <no keywords "
                       "defined>",
                       "byte-order-mark-error.cginc:1:22: error: 'return': type does not match, or is not convertible "
                       "to, the function's return type"});
}

// ---- AlphaToMask ------------------------------------------------------------------

// Vulkan leaves the coverage of alphas between 0 and 1 to the implementation;
// alpha 0 covers no sample and alpha 1 all of them.
TEST(UnityCompat, AlphaToMaskDropsWhatAlphaDoesNotCover) {
  DiagnosticList diagnostics;
  auto frame = renderFixture("alpha-to-mask.scene.json", diagnostics);
  ASSERT_TRUE(frame) << testing::PrintToString(messages(diagnostics));
  EXPECT_EQ(frame->validationMessages, std::vector<std::string>{});
  EXPECT_EQ(frame->stats.pipelinesBound, 2u);  // AlphaToMask [_AlphaToMask] is part of the pipeline key
  const auto red = [&](int x, int y) { return frame->image.at(x, y).x; };
  EXPECT_EQ(red(8, 8), 0.0) << "masked, alpha 0: the background";
  EXPECT_EQ(red(24, 8), 1.0) << "masked, alpha 1";
  EXPECT_EQ(red(8, 24), 1.0) << "not masked, alpha 0";
  EXPECT_EQ(red(24, 24), 1.0) << "not masked, alpha 1";
}

}  // namespace
}  // namespace prism
