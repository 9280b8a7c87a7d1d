#include "unity_corpus.h"

#include <cstdlib>
#include <filesystem>

#include "run_command.h"

namespace fs = std::filesystem;

namespace prism::test {

namespace {

fs::path corpusLocation() {
  if (const char* env = std::getenv("PRISM_UNITY_SHADERS"); env && *env) return env;
  return fs::path(sourceDir()) / ".." / "shared" / "unity";
}

}  // namespace

std::optional<std::string> unityCorpus() {
  const fs::path where = corpusLocation();
  std::error_code error;
  if (!fs::is_directory(where / "builtin_shaders-5.4.6f3", error)) return std::nullopt;
  return fs::absolute(where).lexically_normal().string();
}

std::string unityCorpusMissing() {
  return "Unity's built-in shaders are not at " + corpusLocation().string() +
         " (set PRISM_UNITY_SHADERS to the folder holding builtin_shaders-5.4.6f3/)";
}

}  // namespace prism::test
