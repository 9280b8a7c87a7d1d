// Render tests: every examples/scenes/NAME.scene.json with NAME.scene.json.expected.png
// beside it is rendered by the real `prism render` on lavapipe with the
// validation layers on, and compared with
//   NAME.scene.json.expected.png         fuzzy: per channel within 3/255, an edge may move one pixel,
//                                        at most 0.1% of pixels may fail
//   NAME.scene.json.expected.stats.json  the frame statistics, exactly (draw calls, batches, variants, ...)
// A validation message fails the test. Re-bless: PRISM_BLESS=1 ctest --test-dir build -R render

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "example_scenes.h"
#include "golden_image.h"
#include "run_command.h"
#include "prism/scene/png.h"

namespace fs = std::filesystem;

namespace {

class Render : public testing::TestWithParam<std::string> {};

TEST_P(Render, MatchesGoldenImageAndStatistics) {
  const std::string scene = GetParam();
  const std::string full = std::string(prism::test::sourceDir()) + "/" + scene;
  const std::string out = (fs::temp_directory_path() / ("prism-render-" + std::to_string(getpid()) + ".png")).string();
  const auto r = prism::test::runPrism({"render", scene, "-o", out, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  nlohmann::json stats = nlohmann::json::parse(r.out);
  EXPECT_EQ(stats["validationMessages"], nlohmann::json::array());
  stats.erase("device");  // the statistics must not depend on the machine
  prism::DiagnosticList diagnostics;
  auto actual = prism::scene::loadPng(out, diagnostics);
  ASSERT_TRUE(actual);
  if (prism::test::blessing()) {
    fs::copy_file(out, full + ".expected.png", fs::copy_options::overwrite_existing);
    prism::test::writeFile(full + ".expected.stats.json", stats.dump(2) + "\n");
    return;
  }
  EXPECT_EQ(stats, nlohmann::json::parse(prism::test::readFileOrEmpty(full + ".expected.stats.json")));
  auto expected = prism::scene::loadPng(full + ".expected.png", diagnostics);
  ASSERT_TRUE(expected);
  const prism::test::GoldenMatch match = prism::test::matchGoldenImage(*actual, *expected);
  EXPECT_TRUE(match.matches) << match.summary;
  fs::remove(out);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Render, testing::ValuesIn(prism::test::exampleScenes(".expected.png")), prism::test::sceneTestName);

}  // namespace
