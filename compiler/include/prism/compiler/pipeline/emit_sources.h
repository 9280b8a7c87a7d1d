#pragma once
// Step (`--emit glsl,msl,hlsl`): SPIRV-Cross sources beside each blob, for
// reading what a variant became. SPIRV-Cross's exceptions stop here.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/compile_cache.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism::pipeline {

// "glsl" (GLSL 450 with Vulkan semantics), "msl" or "hlsl" (SM 5.0); nullopt,
// with an error at `at` naming `what`, when SPIRV-Cross refuses the module.
std::optional<std::string> crossCompileSpirv(const std::vector<uint32_t>& spirv, const std::string& language,
                                             const SourceLocation& at, const std::string& what,
                                             DiagnosticList& diagnostics);

// "blobs/<hash>.<language>" -> source, for every blob and language.
std::map<std::string, std::string> emitSources(const std::map<std::string, CompileCache::Entry>& blobs,
                                               const std::vector<std::string>& languages, const SourceLocation& at,
                                               DiagnosticList& diagnostics);

}  // namespace prism::pipeline
