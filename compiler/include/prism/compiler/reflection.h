#pragma once
// Reflection of SPIR-V with SPIRV-Cross into the manifest's StageReflection.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/glslang_frontend.h"
#include "prism/manifest/reflection.h"
#include "prism/diagnostics/diagnostic.h"
#include "prism/manifest/reflection.h"

namespace prism {

// The stage comes from the module's entry point. nullopt (with a diagnostic at
// `where`) if SPIRV-Cross cannot read the module or it is neither stage.
std::optional<StageReflection> reflectSpirv(const std::vector<uint32_t>& spirv, const SourceLocation& where,
                                            DiagnosticList& diagnostics);

// Problems where the vertex stage's outputs do not feed the fragment stage's
// inputs (a missing location or a different type), as messages.
std::vector<std::string> stageInterfaceMismatches(const StageReflection& vertex, const StageReflection& fragment);

}  // namespace prism
