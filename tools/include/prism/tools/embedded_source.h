#pragma once
// Writes the C++ that embeds compiled shaders in a program (`prism embed`):
// a source defining each manifest and its blobs as constant byte arrays and
// an accessor returning them as prism::runtime::EmbeddedShaders
// (prism/runtime/embedded_shaders.h), and a header declaring the accessor.
// Everything is constant-initialized, so the accessor works even during
// static initialization. Reads manifests only: no compiler, no runtime.

#include <optional>
#include <string>
#include <vector>

#include "prism/diagnostics/diagnostic.h"

namespace prism::tools {

struct ShaderToEmbed {
  std::string manifestName;  // "My Shader.manifest.json"
  std::string manifestJson;
  std::vector<std::pair<std::string, std::string>> blobs;  // hash -> bytes, in manifest order
};

// A manifest and the blobs it names, read from beside it; each blob must
// match its hash.
std::optional<ShaderToEmbed> readShaderToEmbed(const std::string& manifestPath, DiagnosticList& diagnostics);

// True for "name" or "space::name" (C++ identifiers).
bool isQualifiedCppName(const std::string& name);

struct EmbeddedSource {
  std::string header, source;
};

// `function` is a qualified C++ name; its namespaces are opened around it.
EmbeddedSource generateEmbeddedSource(const std::vector<ShaderToEmbed>& shaders, const std::string& function);

}  // namespace prism::tools
