#pragma once
// Where `prism compile` puts a shader's manifest: NAME.manifest.json in the
// output folder (its blobs go beside it, manifest::blobFileName).

#include <string>

namespace prism {

// "x/My Shader.shader" -> "My Shader.manifest.json"
std::string manifestFileName(const std::string& shaderPath);

}  // namespace prism
