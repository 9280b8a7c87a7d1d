#pragma once
// Where `prism compile` puts a shader's outputs: NAME.manifest.json in the
// output folder, each blob at blobs/HASH.spv beside it.

#include <string>

namespace prism {

// "x/My Shader.shader" -> "My Shader.manifest.json"
std::string manifestFileName(const std::string& shaderPath);

// "blobs/<hash>.spv", relative to the manifest's folder
std::string blobFileName(const std::string& hash);

}  // namespace prism
