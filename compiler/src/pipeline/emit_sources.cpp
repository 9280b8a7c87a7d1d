#include "prism/compiler/pipeline/emit_sources.h"

#include <spirv_glsl.hpp>
#include <spirv_hlsl.hpp>
#include <spirv_msl.hpp>
#include <spirv_cross_c.h>  // for its version macros only

namespace prism::pipeline {
namespace {

std::string compileWithSpirvCross(const std::vector<uint32_t>& spirv, const std::string& language) {
  if (language == "glsl" || language == "glsl-vk" || language == "glsl-gl") {
    spirv_cross::CompilerGLSL compiler(spirv);
    spirv_cross::CompilerGLSL::Options o;
    o.version = 450;
    o.es = false;
    // OpenGL GLSL has no descriptor sets or push constants: SPIRV-Cross
    // drops the sets and turns push constants into a plain uniform block.
    o.vulkan_semantics = language != "glsl-gl";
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

// "vert", "frag", ... from the module's entry point, for file names.
std::string stageSuffix(const std::vector<uint32_t>& spirv) {
  try {
    switch (spirv_cross::Compiler(spirv).get_execution_model()) {
      case spv::ExecutionModelVertex: return "vert";
      case spv::ExecutionModelFragment: return "frag";
      case spv::ExecutionModelGeometry: return "geom";
      case spv::ExecutionModelGLCompute: return "comp";
      default: return "stage";
    }
  } catch (const std::exception&) {
    return "stage";  // crossCompileSpirv reports the problem
  }
}

// The file extension of a language: Vulkan GLSL is .glsl, OpenGL GLSL .gl.glsl.
std::string languageExtension(const std::string& language) {
  if (language == "glsl" || language == "glsl-vk") return "glsl";
  if (language == "glsl-gl") return "gl.glsl";
  return language;
}

}  // namespace

bool isEmitLanguage(const std::string& language) {
  return language == "glsl" || language == "glsl-vk" || language == "glsl-gl" || language == "msl" ||
         language == "hlsl";
}

std::string spirvCrossVersion() {
  return "SPIRV-Cross C API " + std::to_string(SPVC_C_API_VERSION_MAJOR) + "." +
         std::to_string(SPVC_C_API_VERSION_MINOR) + "." + std::to_string(SPVC_C_API_VERSION_PATCH);
}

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
        files["blobs/" + hash + "." + stageSuffix(blob.spirv) + "." + languageExtension(language)] =
            std::move(*source);
  return files;
}

}  // namespace prism::pipeline
