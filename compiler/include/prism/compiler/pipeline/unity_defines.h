#pragma once
// The macros Unity's shader compiler predefines for one stage of one variant:
// the Unity profile's (UNITY_VERSION, SHADER_API_*, tier macros; data, see
// unity_profile.h), SHADER_TARGET, UNITY_COLORSPACE_GAMMA, SHADER_STAGE_*,
// then the -D/-U edits, then the keywords.

#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/compile_options.h"
#include "prism/compiler/glslang_frontend.h"

namespace prism::pipeline {

struct PredefinedMacro {
  std::string name;
  std::string value;
};

// Everything the predefined macros depend on.
struct StageDefineInputs {
  ShaderStage stage = ShaderStage::Vertex;
  std::string target = "2.5";            // `#pragma target`
  scene::ColorSpace colorSpace = scene::ColorSpace::Gamma;
  bool halfPrecision = false;
  std::vector<std::string> keywords;  // the variant's keywords this stage sees, in keyword order
  const UnityProfile* profile = nullptr;  // null: the built-in default
  int tier = kDefaultGraphicsTier;
  std::vector<MacroEdit> edits;  // -D / -U, in order
};

// In the order they are defined (docs/COMPILER.md lists them).
std::vector<PredefinedMacro> unityPredefinedMacros(const StageDefineInputs& inputs);

// "#define NAME VALUE\n" for each, compiled before the program.
std::string definePreamble(const std::vector<PredefinedMacro>& macros);

// "3.0" -> "30", as Unity's SHADER_TARGET; "25" when there are no digits.
std::string shaderTargetNumber(const std::string& target);

}  // namespace prism::pipeline
