// Render tests: every examples/scenes/NAME.scene.json with NAME.scene.json.expected.png
// beside it is rendered by the real `prism render` on lavapipe with the
// validation layers on, and compared with
//   NAME.scene.json.expected.png         fuzzy: per channel within 3/255, an edge may move one pixel,
//                                        at most 0.1% of pixels may fail
//   NAME.scene.json.expected.stats.json  the frame statistics, exactly (draw calls, batches, variants, ...)
// A validation message fails the test. Scenes drawing Unity's built-in shaders (`unity:NAME`) get
// --unity-shaders with the corpus (unity_corpus.h) and are skipped, saying so, without it.
// Re-bless: PRISM_BLESS=1 ctest --test-dir build -R render

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "example_scenes.h"
#include "golden_render.h"
#include "prism/scene/png.h"
#include "run_command.h"
#include "unity_corpus.h"

namespace fs = std::filesystem;

namespace {

class Render : public testing::TestWithParam<std::string> {};

TEST_P(Render, MatchesGoldenImageAndStatistics) {
  const std::string scene = GetParam();
  const std::string full = std::string(prism::test::sourceDir()) + "/" + scene;
  const std::string out = (fs::temp_directory_path() / ("prism-render-" + std::to_string(getpid()) + ".png")).string();
  std::vector<std::string> args = {"render", scene, "-o", out, "--json"};
  if (prism::test::usesUnityShaders(scene)) {
    const auto unity = prism::test::unityShadersArguments();
    if (!unity) GTEST_SKIP() << prism::test::unityCorpusMissing();
    args.insert(args.end(), unity->begin(), unity->end());
  }
  const auto r = prism::test::runPrism(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  nlohmann::json stats = nlohmann::json::parse(r.out);
  EXPECT_EQ(stats["validationMessages"], nlohmann::json::array());
  stats.erase("device");  // the statistics must not depend on the machine
  prism::test::expectGoldenRender(out, full, &stats);
  fs::remove(out);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Render, testing::ValuesIn(prism::test::exampleScenes(".expected.png")), prism::test::sceneTestName);

}  // namespace

namespace {

// Unity's Unlit/Texture on a quad that fills a 64x64 orthographic view shows its 64x64
// texture texel for texel, upright: the file's top row at the top of the image.
TEST(UnlitTexture, QuadFillingTheOrthographicViewShowsEveryTexelUpright) {
  const auto unity = prism::test::unityShadersArguments();
  if (!unity) GTEST_SKIP() << prism::test::unityCorpusMissing();
  const std::string out = (fs::temp_directory_path() / ("prism-texel-" + std::to_string(getpid()) + ".png")).string();
  std::vector<std::string> args = {"render", "tests/fixtures/render/unlit-texture-texel-exact.scene.json", "-o", out};
  args.insert(args.end(), unity->begin(), unity->end());
  const auto r = prism::test::runPrism(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  prism::DiagnosticList diagnostics;
  const auto image = prism::scene::loadPng(out, diagnostics);
  const auto texture =
      prism::scene::loadPng(std::string(prism::test::sourceDir()) + "/examples/scenes/textures/texel-grid.png", diagnostics);
  ASSERT_TRUE(image && texture);
  ASSERT_EQ(image->width, 64);
  ASSERT_EQ(image->height, 64);
  size_t wrong = 0;
  std::string first;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 3; ++c)
        if (image->texel(x, y)[c] != texture->texel(x, y)[c] && wrong++ == 0)
          first = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") channel " + std::to_string(c) + ": " +
                  std::to_string(image->texel(x, y)[c] * 255) + " vs the texel's " + std::to_string(texture->texel(x, y)[c] * 255);
  EXPECT_EQ(wrong, 0u) << first;
  fs::remove(out);
}

}  // namespace
