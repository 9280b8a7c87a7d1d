#include "prism/tools/compiling_shader_provider.h"

#include "prism/compiler/manifest.h"

namespace prism::tools {
namespace {

// The in-process manifest goes through the same JSON reader as one from disk,
// so a shader compiled on the fly cannot differ from a precompiled one.
std::optional<runtime::LoadedShader> load(const Manifest& manifest,
                                          const std::map<std::string, std::vector<uint32_t>>& blobs,
                                          const std::string& shaderPath, DiagnosticList& diagnostics) {
  const runtime::BlobLookup inMemory = [&](const std::string& hash) -> std::optional<std::string> {
    auto it = blobs.find(hash);
    if (it == blobs.end()) return std::nullopt;
    return std::string(reinterpret_cast<const char*>(it->second.data()), it->second.size() * sizeof(uint32_t));
  };
  return runtime::loadManifestText(manifestJson(manifest).dump(), shaderPath, inMemory, diagnostics);
}

}  // namespace

std::optional<runtime::LoadedShader> CompilingShaderProvider::compiledShader(const std::string& shaderPath,
                                                                             scene::ColorSpace colorSpace,
                                                                             DiagnosticList& diagnostics) {
  CompileOptions options = options_;
  options.colorSpace = colorSpace == scene::ColorSpace::Linear ? ColorSpace::Linear : ColorSpace::Gamma;
  options.noteDescriptorLayouts = false;  // a note for readers of `prism compile`, not for a renderer
  auto compiled = compileShader(shaderPath, options, diagnostics);
  if (!compiled) return std::nullopt;
  return load(compiled->manifest, compiled->blobs, shaderPath, diagnostics);
}

std::optional<runtime::LoadedShader> CompilingShaderProvider::keywordModel(const std::string& shaderPath,
                                                                           DiagnosticList& diagnostics) {
  auto expanded = expandShaderFile(shaderPath, options_, diagnostics);
  if (!expanded) return std::nullopt;
  return load(expanded->manifest, {}, shaderPath, diagnostics);
}

}  // namespace prism::tools
