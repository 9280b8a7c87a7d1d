#pragma once
// Which shaders the reference can judge (docs/VALIDATION.md): those that light
// with the shader library's standard model. The rule: the shader's own files
// (the .shader and what it #includes from outside the shader library) include
// "UnityPBSLighting.cginc" and call UNITY_BRDF_PBS. `prism validate --model`
// overrides it.

#include <string>

#include "prism/compiler/source_files.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism::validation {

enum class LightingModel { Auto, Standard, None };

// Reads `shaderPath` and the files it includes; an unreadable include is
// not an error here (the compiler reports it), it only cannot vouch.
bool usesStandardModel(const std::string& shaderPath, const IncludeResolver& resolver);

}  // namespace prism::validation
