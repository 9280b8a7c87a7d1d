#include "prism/manifest/manifest_files.h"

#include <filesystem>

namespace prism {

std::string manifestFileName(const std::string& shaderPath) {
  return std::filesystem::path(shaderPath).stem().string() + ".manifest.json";
}

}  // namespace prism
