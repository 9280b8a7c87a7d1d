#include "prism/compiler/pipeline/unity_defines.h"

namespace prism::pipeline {
std::string shaderTargetNumber(const std::string& target) {
  std::string digits;
  for (char c : target)
    if (c >= '0' && c <= '9') digits += c;
  if (digits.size() == 1) digits += '0';
  return digits.empty() ? "25" : digits.substr(0, 2);
}

std::vector<PredefinedMacro> unityPredefinedMacros(const StageDefineInputs& inputs) {
  const UnityProfile& profile =
      inputs.profile ? *inputs.profile : *UnityProfileTable::builtin().find(kDefaultUnityVersion);
  std::vector<std::pair<std::string, std::string>> defined = profile.macrosFor(inputs.tier);
  defined.emplace_back("SHADER_TARGET", shaderTargetNumber(inputs.target));
  if (inputs.colorSpace == scene::ColorSpace::Gamma) defined.emplace_back("UNITY_COLORSPACE_GAMMA", "1");
  if (inputs.halfPrecision) defined.emplace_back("PRISM_HALF_PRECISION", "1");
  defined.emplace_back(inputs.stage == ShaderStage::Vertex ? "SHADER_STAGE_VERTEX" : "SHADER_STAGE_FRAGMENT", "1");
  // No UNITY_PASS_*: Unity defines those only in code its surface-shader
  // generator writes, and vertex/fragment shaders rely on that (docs/UNITY.md).
  for (const MacroEdit& edit : inputs.edits) applyMacroEdit(defined, edit);
  // A keyword is the variant's identity: it is defined whatever -D/-U said.
  for (const std::string& keyword : inputs.keywords) applyMacroEdit(defined, {keyword, std::string("1")});
  std::vector<PredefinedMacro> macros;
  for (auto& [name, value] : defined) macros.push_back({std::move(name), std::move(value)});
  return macros;
}

std::string definePreamble(const std::vector<PredefinedMacro>& macros) {
  std::string text;
  for (const PredefinedMacro& macro : macros) text += "#define " + macro.name + " " + macro.value + "\n";
  return text;
}

}  // namespace prism::pipeline
