// prism_add_shaders(... EMBED) in Prism's own build: the tutorial shader,
// compiled by the build and linked into this test program, loads from memory.

#include <gtest/gtest.h>

#include "prism/runtime/shader_library.h"
#include "prism_unit_tests_shaders.h"

namespace prism::test {
namespace {

TEST(EmbeddedBuild, TheBuildLinksTheTutorialShaderIntoTheTests) {
  const runtime::EmbeddedShaders shaders = prism_unit_tests_shaders();
  ASSERT_EQ(shaders.count, 1u);
  const runtime::EmbeddedShader* tutorial = shaders.find("My First Lighting Shader.manifest.json");
  ASSERT_TRUE(tutorial);
  DiagnosticList diagnostics;
  auto loaded = runtime::loadEmbeddedShader(*tutorial, diagnostics);
  ASSERT_TRUE(loaded);
  EXPECT_EQ(loaded->name, "Custom/My First Lighting Shader");
  ASSERT_EQ(loaded->passes.size(), 2u);
  EXPECT_EQ(loaded->passes[0].variants.size(), 2u);
  EXPECT_EQ(loaded->passes[1].variants.size(), 5u);
  EXPECT_EQ(loaded->blobs.size(), tutorial->blobCount);
}

}  // namespace
}  // namespace prism::test
