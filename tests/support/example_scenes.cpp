#include "example_scenes.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "run_command.h"

namespace fs = std::filesystem;

namespace prism::test {

std::vector<std::string> exampleScenes(bool withGolden) {
  const std::string suffix = ".scene.json";
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(fs::path(sourceDir()) / "examples/scenes")) {
    const std::string path = entry.path().string();
    if (path.size() <= suffix.size() || path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    if (withGolden && !fs::exists(path + ".expected.png")) continue;
    out.push_back(fs::relative(entry.path(), sourceDir()).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string sceneTestName(const std::string& scenePath) {
  std::string n = fs::path(scenePath).stem().stem().string();
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

}  // namespace prism::test
