#include "prism/compiler/pipeline/unity_defines.h"

namespace prism::pipeline {
namespace {

std::string upper(std::string text) {
  for (char& c : text)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return text;
}

}  // namespace

std::string shaderTargetNumber(const std::string& target) {
  std::string digits;
  for (char c : target)
    if (c >= '0' && c <= '9') digits += c;
  if (digits.size() == 1) digits += '0';
  return digits.empty() ? "25" : digits.substr(0, 2);
}

std::vector<PredefinedMacro> unityPredefinedMacros(const StageDefineInputs& inputs) {
  std::vector<PredefinedMacro> macros = {
      {"SHADER_API_VULKAN", "1"},
      {"SHADER_TARGET", shaderTargetNumber(inputs.target)},
      {"UNITY_VERSION", "540"},
  };
  if (inputs.colorSpace == scene::ColorSpace::Gamma) macros.push_back({"UNITY_COLORSPACE_GAMMA", "1"});
  if (inputs.halfPrecision) macros.push_back({"PRISM_HALF_PRECISION", "1"});
  macros.push_back({inputs.stage == ShaderStage::Vertex ? "SHADER_STAGE_VERTEX" : "SHADER_STAGE_FRAGMENT", "1"});
  if (inputs.lightMode) macros.push_back({"UNITY_PASS_" + upper(*inputs.lightMode), "1"});
  for (const std::string& keyword : inputs.keywords) macros.push_back({keyword, "1"});
  return macros;
}

std::string definePreamble(const std::vector<PredefinedMacro>& macros) {
  std::string text;
  for (const PredefinedMacro& macro : macros) text += "#define " + macro.name + " " + macro.value + "\n";
  return text;
}

}  // namespace prism::pipeline
