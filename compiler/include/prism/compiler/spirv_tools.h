#pragma once
// SPIRV-Tools: optimization at the level asked for, and validation. Every
// blob Prism writes has passed validation.

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "prism/diagnostics/diagnostic.h"

namespace prism {

enum class OptimizationLevel { None, Size, Performance };

const char* optimizationLevelName(OptimizationLevel level);  // "none", "size", "performance"
std::optional<OptimizationLevel> parseOptimizationLevel(const std::string& text);

// HLSL from glslang always needs SPIRV-Tools' legalization; the level adds
// the size or performance passes after it. nullopt (with a diagnostic at
// `where`) when a pass fails.
std::optional<std::vector<uint32_t>> optimizeSpirv(const std::vector<uint32_t>& spirv, OptimizationLevel level,
                                                   const SourceLocation& where, DiagnosticList& diagnostics);

// Removes what only reflection needs (HLSL semantics) and, when asked, all
// debug names and lines.
std::optional<std::vector<uint32_t>> stripSpirv(const std::vector<uint32_t>& spirv, bool stripDebugInfo,
                                                const SourceLocation& where, DiagnosticList& diagnostics);

// A vertex module without its outputs at locations outside `consumed` (the
// fragment stage's inputs): their stores, the code only they needed and the
// variables go. Vulkan, unlike D3D, keeps an interpolator nobody reads, and
// its validation layer reports it. Built-in outputs are all kept.
std::optional<std::vector<uint32_t>> dropUnconsumedOutputs(const std::vector<uint32_t>& vertex,
                                                           const std::set<uint32_t>& consumed,
                                                           const SourceLocation& where, DiagnosticList& diagnostics);

// spirv-val for Vulkan 1.0; problems become errors at `where`.
bool validateSpirv(const std::vector<uint32_t>& spirv, const SourceLocation& where, DiagnosticList& diagnostics);

std::string spirvToolsVersion();

}  // namespace prism
