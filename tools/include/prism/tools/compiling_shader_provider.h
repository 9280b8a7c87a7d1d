#pragma once
// The shader provider of tools (the prism CLI, validation, tests): a shader
// that is neither embedded nor in a manifest folder is compiled in memory, as
// `prism compile` would, and nothing is written. A game links the runtime
// without it, so its shaders must be compiled at build time.

#include <optional>
#include <string>

#include "prism/compiler/compile_pipeline.h"
#include "prism/runtime/shader_provider.h"

namespace prism::tools {

class CompilingShaderProvider final : public runtime::ShaderProvider {
 public:
  // `options` as for `prism compile`; the colour space comes from each request.
  explicit CompilingShaderProvider(CompileOptions options) : options_(std::move(options)) {}

  std::optional<runtime::LoadedShader> compiledShader(const std::string& shaderPath, scene::ColorSpace colorSpace,
                                                      DiagnosticList& diagnostics) override;
  // Parsed and expanded only (expandShaderFile).
  std::optional<runtime::LoadedShader> keywordModel(const std::string& shaderPath, DiagnosticList& diagnostics) override;

 private:
  CompileOptions options_;
};

}  // namespace prism::tools
