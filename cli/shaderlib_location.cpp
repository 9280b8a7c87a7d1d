#include "shaderlib_location.h"

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace prism::cli {

std::string bundledShaderlibDir() {
  if (const char* fromEnvironment = std::getenv("PRISM_SHADERLIB")) return fromEnvironment;
  // An installed prism finds it at PREFIX/share/prism/shaderlib, beside PREFIX/bin.
  std::error_code ignored;
  const fs::path installed = fs::read_symlink("/proc/self/exe", ignored).parent_path() / "../share/prism/shaderlib";
  if (!ignored && fs::is_directory(installed, ignored)) return installed.lexically_normal().string();
  return PRISM_BUILD_TREE_SHADERLIB_DIR;
}

}  // namespace prism::cli
