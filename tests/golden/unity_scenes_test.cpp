// Scenes drawn with Unity 5.4's own built-in shaders, unmodified
// (examples/scenes/unity/, docs/SCENE.md "Skybox"): each NAME.scene.json with
// NAME.scene.json.expected.png beside it is rendered by `prism render
// --unity-shaders CORPUS` on lavapipe with the validation layers on and
// compared as the other example scenes are (tests/golden/render_test.cpp):
// the picture within 3/255 (an edge may move a pixel), the statistics exactly.
// Standard and StandardSpecular, whose variants are too many to compile all,
// are compiled from tests/fixtures/collections/unity54-standard.collection.json
// (and the skyboxes from examples/scenes/unity/skyboxes.collection.json) for
// scenes whose name starts with "standard"; the 5.4 profile's
// multi_compile_fwdbase declares LIGHTMAP_OFF and DYNAMICLIGHTMAP_OFF, which
// the renderer turns on (no lightmaps), as Standard's main light and SH need.
// -w: the corpus' own warnings
// (skip_variants of undeclared keywords) are not the scene's. Skipped, saying
// so, without the corpus (tests/support/unity_corpus.h).
// Re-bless: PRISM_BLESS=1 ctest --test-dir build -R unity_scene

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "golden_render.h"
#include "run_command.h"
#include "unity_corpus.h"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> unityScenes() {
  std::vector<std::string> out;
  const fs::path folder = fs::path(prism::test::sourceDir()) / "examples/scenes/unity";
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string path = entry.path().string();
    if (path.size() > 11 && path.compare(path.size() - 11, 11, ".scene.json") == 0 && fs::exists(path + ".expected.png"))
      out.push_back(fs::relative(entry.path(), prism::test::sourceDir()).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string testName(const testing::TestParamInfo<std::string>& info) {
  std::string n = fs::path(info.param).stem().stem().string();
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

class UnityScene : public testing::TestWithParam<std::string> {};

TEST_P(UnityScene, MatchesGoldenImageAndStatistics) {
  const auto corpus = prism::test::unityCorpus();
  if (!corpus) GTEST_SKIP() << prism::test::unityCorpusMissing();
  const std::string scene = GetParam();
  const std::string full = std::string(prism::test::sourceDir()) + "/" + scene;
  const std::string out = (fs::temp_directory_path() / ("prism-unity-" + std::to_string(getpid()) + ".png")).string();
  std::vector<std::string> args = {"render", scene, "-o", out, "--json", "--unity-shaders",
                                   *corpus + "/builtin_shaders-5.4.6f3", "-w"};
  if (fs::path(scene).filename().string().rfind("standard", 0) == 0)
    args.insert(args.end(), {"--collection", "tests/fixtures/collections/unity54-standard.collection.json", "--collection",
                             "examples/scenes/unity/skyboxes.collection.json"});
  const auto r = prism::test::runPrism(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  nlohmann::json stats = nlohmann::json::parse(r.out);
  EXPECT_EQ(stats["validationMessages"], nlohmann::json::array());
  stats.erase("device");
  // Where the corpus lies differs between checkouts; the golden names it UNITY.
  for (auto& diagnostic : stats["diagnostics"]) {
    std::string file = diagnostic.value("file", "");
    if (file.rfind(*corpus + "/", 0) == 0) diagnostic["file"] = "UNITY" + file.substr(corpus->size());
  }
  prism::test::expectGoldenRender(out, full, &stats);
  fs::remove(out);
}

INSTANTIATE_TEST_SUITE_P(Scenes, UnityScene, testing::ValuesIn(unityScenes()), testName);

// A scene naming `unity:` shaders without the folder is a located error, not a crash.
TEST(UnityScenePaths, NeedTheUnityShadersFolder) {
  const auto r = prism::test::runPrismOnTerminal(
      {"render", "examples/scenes/unity/skybox-cubemap.scene.json", "-o", "/dev/null", "--color=never"});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.out.find("examples/scenes/unity/skybox-cubemap.scene.json: error: /skybox/shader: "
                       "'unity:DefaultResourcesExtra/Skybox-Cubed.shader' needs Unity's built-in shaders: "
                       "give --unity-shaders DIR"),
            std::string::npos)
      << r.out;
}

}  // namespace
