#pragma once
// The example scenes as test parameters.

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace prism::test {

// examples/scenes/*.scene.json relative to the source tree, sorted; with a
// suffix, only scenes that have the file SCENE + suffix beside them.
std::vector<std::string> exampleScenes(const std::string& requiredSuffix = "");

// "examples/scenes/point-light.scene.json" -> "point_light"
std::string sceneTestName(const testing::TestParamInfo<std::string>& info);

}  // namespace prism::test
