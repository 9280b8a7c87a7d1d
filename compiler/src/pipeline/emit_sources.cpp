#include "prism/compiler/pipeline/emit_sources.h"

#include <spirv_glsl.hpp>
#include <spirv_hlsl.hpp>
#include <spirv_msl.hpp>

namespace prism::pipeline {
namespace {

std::string compileWithSpirvCross(const std::vector<uint32_t>& spirv, const std::string& language) {
  if (language == "glsl") {
    spirv_cross::CompilerGLSL compiler(spirv);
    spirv_cross::CompilerGLSL::Options o;
    o.version = 450;
    o.es = false;
    o.vulkan_semantics = true;
    compiler.set_common_options(o);
    return compiler.compile();
  }
  if (language == "msl") {
    spirv_cross::CompilerMSL compiler(spirv);
    return compiler.compile();
  }
  spirv_cross::CompilerHLSL compiler(spirv);
  spirv_cross::CompilerHLSL::Options o;
  o.shader_model = 50;
  compiler.set_hlsl_options(o);
  return compiler.compile();
}

}  // namespace

std::optional<std::string> crossCompileSpirv(const std::vector<uint32_t>& spirv, const std::string& language,
                                             const SourceLocation& at, const std::string& what,
                                             DiagnosticList& diagnostics) {
  try {
    return compileWithSpirvCross(spirv, language);
  } catch (const std::exception& e) {
    diagnostics.error(at, "SPIRV-Cross could not emit " + language + " for " + what + ": " + e.what());
    return std::nullopt;
  }
}

std::map<std::string, std::string> emitSources(const std::map<std::string, CompileCache::Entry>& blobs,
                                               const std::vector<std::string>& languages, const SourceLocation& at,
                                               DiagnosticList& diagnostics) {
  std::map<std::string, std::string> files;
  for (const std::string& language : languages)
    for (const auto& [hash, blob] : blobs)
      if (auto source = crossCompileSpirv(blob.spirv, language, at, "blob " + hash, diagnostics))
        files["blobs/" + hash + "." + language] = std::move(*source);
  return files;
}

}  // namespace prism::pipeline
