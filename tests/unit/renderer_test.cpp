// The runtime's shader sources and the Renderer: without a provider nothing
// is compiled and a missing shader is an error naming it; one Renderer draws
// many frames, each exactly as a Renderer made for it would.

#include <gtest/gtest.h>

#include <string>

#include "prism/runtime/renderer.h"
#include "prism/runtime/shader_library.h"
#include "prism/tools/compiling_shader_provider.h"
#include "run_command.h"

namespace prism::test {
namespace {

std::string messages(const DiagnosticList& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += formatDiagnostic(d) + "\n";
  return out;
}

TEST(ShaderCache, WithoutAProviderAMissingShaderIsAnErrorNamingIt) {
  runtime::ShaderCache game({});  // no embedded shaders, no manifest folder, no provider
  DiagnosticList d;
  EXPECT_EQ(game.get("shaders/Missing.shader", d), nullptr);
  EXPECT_EQ(messages(d), "shaders/Missing.shader: error: no compiled shader for 'shaders/Missing.shader': "
                         "Missing.manifest.json is not embedded and no manifest folder is given\n");

  runtime::ShaderCache planning({}, scene::ColorSpace::Gamma, runtime::ShaderCache::Load::KeywordModelOnly);
  d = {};
  EXPECT_EQ(planning.get("shaders/Missing.shader", d), nullptr);
  EXPECT_TRUE(d.hasErrors());
  EXPECT_NE(messages(d).find("needs a shader provider"), std::string::npos) << messages(d);
}

TEST(ShaderCache, AProviderBuildsForTheCachesColourSpace) {
  CompileOptions options;
  options.includes.shaderlibDir = std::string(sourceDir()) + "/shaderlib";
  options.cacheDirectory = std::nullopt;
  tools::CompilingShaderProvider compiler(options);
  const std::string tutorial = std::string(sourceDir()) + "/examples/tutorial/My First Lighting Shader.shader";
  for (const scene::ColorSpace space : {scene::ColorSpace::Gamma, scene::ColorSpace::Linear}) {
    runtime::ShaderCache cache({{}, std::nullopt, &compiler}, space);
    DiagnosticList d;
    const runtime::LoadedShader* shader = cache.get(tutorial, d);
    ASSERT_TRUE(shader) << messages(d);
    EXPECT_EQ(shader->colorSpace, space);
    EXPECT_FALSE(shader->blobs.empty());
  }
}

TEST(Renderer, DrawsManyFramesEachAsAFreshRendererWould) {
  CompileOptions options;
  options.includes.shaderlibDir = std::string(sourceDir()) + "/shaderlib";
  options.cacheDirectory = std::nullopt;
  tools::CompilingShaderProvider compiler(options);
  runtime::RendererOptions setup;
  setup.shaders.provider = &compiler;

  DiagnosticList d;
  auto sky = scene::loadScene(std::string(sourceDir()) + "/examples/scenes/procedural-sky.scene.json", d);
  auto point = scene::loadScene(std::string(sourceDir()) + "/examples/scenes/point-light.scene.json", d);
  ASSERT_TRUE(sky && point) << messages(d);
  point->width /= 2;  // another target size between the two sky frames

  const auto fresh = runtime::renderScene(*sky, setup, {}, d);
  ASSERT_TRUE(fresh) << messages(d);
  runtime::Renderer renderer(setup);
  size_t replayedDraws = 0;
  const auto first = renderer.render(*sky, {}, d, [&](runtime::FrameReplay& frame) {
    replayedDraws = frame.drawCount();
    EXPECT_EQ(frame.draw(frame.drawCount()).pixels, fresh->image.pixels);  // drawing again changes nothing
  });
  const auto other = renderer.render(*point, {}, d);
  const auto again = renderer.render(*sky, {}, d);
  ASSERT_TRUE(first && other && again) << messages(d);
  EXPECT_FALSE(d.hasErrors()) << messages(d);
  EXPECT_EQ(replayedDraws, fresh->stats.drawCalls);
  EXPECT_EQ(first->image.pixels, fresh->image.pixels);
  EXPECT_EQ(again->image.pixels, fresh->image.pixels);
  EXPECT_EQ(other->image.width, point->width);
  EXPECT_EQ(again->stats.pipelinesBound, fresh->stats.pipelinesBound);
  EXPECT_EQ(again->validationMessages, std::vector<std::string>{});
}

}  // namespace
}  // namespace prism::test
