#pragma once
// A test's render against its golden files beside the scene, by the rule of
// golden_image.h: PATH.expected.png and, when the test gives them, the frame
// statistics as PATH.expected.stats.json (exactly). With PRISM_BLESS=1 the
// render and statistics are written as the new golden files instead.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "golden_image.h"
#include "prism/scene/png.h"
#include "run_command.h"

namespace prism::test {

inline void expectGoldenRender(const std::string& png, const std::string& golden,
                               const nlohmann::json* stats = nullptr) {
  DiagnosticList diagnostics;
  const auto actual = scene::loadPng(png, diagnostics);
  ASSERT_TRUE(actual) << png;
  if (blessing()) {
    std::filesystem::copy_file(png, golden + ".expected.png", std::filesystem::copy_options::overwrite_existing);
    if (stats) writeFile(golden + ".expected.stats.json", stats->dump(2) + "\n");
    return;
  }
  if (stats) EXPECT_EQ(*stats, nlohmann::json::parse(readFileOrEmpty(golden + ".expected.stats.json")));
  const auto expected = scene::loadPng(golden + ".expected.png", diagnostics);
  ASSERT_TRUE(expected) << golden << ".expected.png";
  const GoldenMatch match = matchGoldenImage(*actual, *expected);
  EXPECT_TRUE(match.matches) << match.summary;
}

}  // namespace prism::test
