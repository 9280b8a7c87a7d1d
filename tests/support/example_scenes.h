#pragma once
// The example scenes the render and validation suites run over.

#include <string>
#include <vector>

namespace prism::test {

// examples/scenes/*.scene.json relative to the source tree, sorted; with
// `withGolden`, only those with a NAME.scene.json.expected.png beside them.
std::vector<std::string> exampleScenes(bool withGolden);

// "examples/scenes/point-light.scene.json" -> "point_light", for test names.
std::string sceneTestName(const std::string& scenePath);

}  // namespace prism::test
