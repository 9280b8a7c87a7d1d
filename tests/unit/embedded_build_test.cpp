// prism_add_shaders(... EMBED COLLECTION ...) in Prism's own build: the
// tutorial shader, stripped to the variants of
// tests/fixtures/cmake/point-and-spot.collection.json, compiled by the build
// (UNITY_VERSION 5.4, TIER 2, DEFINES) and linked into this test program, loads from memory.

#include <gtest/gtest.h>

#include "prism/manifest/manifest_reader.h"
#include "prism/runtime/shader_library.h"
#include "prism_unit_tests_shaders.h"

namespace prism::test {
namespace {

TEST(EmbeddedBuild, TheBuildLinksTheCollectedTutorialVariantsIntoTheTests) {
  const runtime::EmbeddedShaders shaders = prism_unit_tests_shaders();
  ASSERT_EQ(shaders.count, 1u);
  const runtime::EmbeddedShader* tutorial = shaders.find("My First Lighting Shader.manifest.json");
  ASSERT_TRUE(tutorial);
  DiagnosticList diagnostics;
  auto loaded = runtime::loadEmbeddedShader(*tutorial, diagnostics);
  ASSERT_TRUE(loaded);
  EXPECT_EQ(loaded->name, "Custom/My First Lighting Shader");
  ASSERT_EQ(loaded->passes.size(), 2u);
  ASSERT_EQ(loaded->passes[0].variants.size(), 1u);
  EXPECT_EQ(loaded->passes[0].variants[0].keywords, std::vector<std::string>{});
  ASSERT_EQ(loaded->passes[1].variants.size(), 2u);
  EXPECT_EQ(loaded->passes[1].variants[0].keywords, std::vector<std::string>{"POINT"});
  EXPECT_EQ(loaded->passes[1].variants[1].keywords, std::vector<std::string>{"SPOT"});
  EXPECT_EQ(loaded->blobs.size(), tutorial->blobCount);
  // UNITY_VERSION, TIER and DEFINES reached prism compile.
  auto manifest = manifest::parseManifest(
      std::string_view(reinterpret_cast<const char*>(tutorial->manifestJson), tutorial->manifestSize), "embedded",
      diagnostics);
  ASSERT_TRUE(manifest);
  EXPECT_EQ(manifest->options.unityVersion, "5.4");
  EXPECT_EQ(manifest->options.tier, 2);
  EXPECT_EQ(manifest->options.defines, (std::vector<std::string>{"-DPRISM_EMBEDDED_BUILD=1", "-DPRISM_BUILD_NOTE=a b"}));
}

}  // namespace
}  // namespace prism::test
