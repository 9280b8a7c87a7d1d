#pragma once
// Step (`--emit glsl,glsl-gl,msl,hlsl`): SPIRV-Cross sources beside each blob, for
// reading what a variant became. SPIRV-Cross's exceptions stop here.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/compile_cache.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism::pipeline {

// Whether `language` is one --emit takes: glsl (or glsl-vk), glsl-gl, msl, hlsl.
bool isEmitLanguage(const std::string& language);

// "SPIRV-Cross C API 0.54.0": SPIRV-Cross has no other version number.
std::string spirvCrossVersion();

// "glsl" or "glsl-vk" (GLSL 450 with Vulkan semantics), "glsl-gl" (GLSL 450
// for OpenGL), "msl" or "hlsl" (SM 5.0); nullopt,
// with an error at `at` naming `what`, when SPIRV-Cross refuses the module.
std::optional<std::string> crossCompileSpirv(const std::vector<uint32_t>& spirv, const std::string& language,
                                             const SourceLocation& at, const std::string& what,
                                             DiagnosticList& diagnostics);

// "blobs/<hash>.<stage>.<ext>" -> source (stage vert or frag; ext glsl,
// gl.glsl, msl or hlsl), for every blob and language.
std::map<std::string, std::string> emitSources(const std::map<std::string, CompileCache::Entry>& blobs,
                                               const std::vector<std::string>& languages, const SourceLocation& at,
                                               DiagnosticList& diagnostics);

}  // namespace prism::pipeline
