// Every resource kind a shader may declare is reflected and bound
// (docs/COMPILER.md, "Resource kinds"; docs/SCENE.md, `buffers`):
// - a StructuredBuffer of structs renders from the material's `buffers`, and a
//   material without them renders with it zero-filled and a warning naming it;
// - a Texture2DArray with a SamplerState renders (a file as its one layer);
// - the reflection of both lists every resource with its layout (golden
//   `prism reflect --json`);
// - a resource the renderer cannot bind (a storage image) is a located error.
// Pictures as tests/golden/render_test.cpp compares them.
// Re-bless: PRISM_BLESS=1 ctest --test-dir build -R resources

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "golden_render.h"
#include "run_command.h"
#include "temp_dir.h"

namespace fs = std::filesystem;

namespace {

const std::string kFolder = "tests/fixtures/resources/";

// Renders a fixture scene; returns its statistics after checking the picture against its golden.
nlohmann::json renderMatchingGolden(const std::string& scene) {
  const std::string full = std::string(prism::test::sourceDir()) + "/" + kFolder + scene;
  prism::test::TempDir dir;
  const std::string out = dir.str() + "/out.png";
  const auto r = prism::test::runPrism({"render", kFolder + scene, "-o", out, "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  nlohmann::json stats = nlohmann::json::parse(r.out, nullptr, false);
  if (r.exitCode != 0 || stats.is_discarded()) return stats;
  EXPECT_EQ(stats["validationMessages"], nlohmann::json::array());
  prism::test::expectGoldenRender(out, full);
  return stats;
}

void expectReflectionGolden(const std::string& shader) {
  prism::test::TempDir dir;
  const auto compiled = prism::test::runPrism({"compile", kFolder + shader + ".shader", "-o", dir.str(), "-q", "--no-cache"});
  ASSERT_EQ(compiled.exitCode, 0) << compiled.err;
  const auto r = prism::test::runPrism({"reflect", dir.str() + "/" + shader + ".manifest.json", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  nlohmann::ordered_json reflection = nlohmann::ordered_json::parse(r.out);
  reflection.erase("file");  // the temporary folder
  const std::string text = reflection.dump(2) + "\n";
  const std::string golden = std::string(prism::test::sourceDir()) + "/" + kFolder + shader + ".reflect.expected.json";
  if (prism::test::blessing()) return prism::test::writeFile(golden, text);
  EXPECT_EQ(text, prism::test::readFileOrEmpty(golden));
}

TEST(Resources, StructuredBufferOfStructsRendersFromTheMaterialsBuffers) {
  const nlohmann::json stats = renderMatchingGolden("structured-lights.scene.json");
  EXPECT_EQ(stats["warnings"],
            nlohmann::json::array({"shader 'Prism Tests/Structured Lights' reads storage buffer '_Lights', which the "
                                   "material's buffers do not fill (docs/SCENE.md): it is bound zero-filled, 32 bytes"}));
}

TEST(Resources, TextureArrayWithSamplerStateRenders) {
  const nlohmann::json stats = renderMatchingGolden("texture-array.scene.json");
  EXPECT_EQ(stats["warnings"], nlohmann::json::array());
}

TEST(Resources, ReflectionListsEveryResourceWithItsLayout) {
  expectReflectionGolden("StructuredLights");
  expectReflectionGolden("TextureArray");
}

TEST(Resources, AStorageImageIsALocatedErrorNotACrash) {
  prism::test::TempDir dir;
  const auto r = prism::test::runPrism(
      {"compile", kFolder + "StorageImage.shader", "-o", dir.str(), "--no-cache", "--color=never"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("tests/fixtures/resources/StorageImage.shader:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error: '_Output' is a resource the renderer cannot bind (uniform and storage buffers, "
                       "textures and samplers only)"),
            std::string::npos)
      << r.err;
}

}  // namespace
