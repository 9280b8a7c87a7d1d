#include "state_translation.h"

#include <strings.h>

#include <cctype>
#include <map>

namespace prism::runtime {

VkBlendFactor blendFactor(const std::string& f) {
  static const std::map<std::string, VkBlendFactor> table = {
      {"One", VK_BLEND_FACTOR_ONE},
      {"Zero", VK_BLEND_FACTOR_ZERO},
      {"SrcColor", VK_BLEND_FACTOR_SRC_COLOR},
      {"SrcAlpha", VK_BLEND_FACTOR_SRC_ALPHA},
      {"DstColor", VK_BLEND_FACTOR_DST_COLOR},
      {"DstAlpha", VK_BLEND_FACTOR_DST_ALPHA},
      {"OneMinusSrcColor", VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR},
      {"OneMinusSrcAlpha", VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA},
      {"OneMinusDstColor", VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR},
      {"OneMinusDstAlpha", VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA},
      {"SrcAlphaSaturate", VK_BLEND_FACTOR_SRC_ALPHA_SATURATE}};
  for (const auto& [name, factor] : table)
    if (strcasecmp(name.c_str(), f.c_str()) == 0) return factor;
  return VK_BLEND_FACTOR_ONE;
}

VkBlendOp blendOp(const std::string& op) {
  if (strcasecmp(op.c_str(), "Sub") == 0) return VK_BLEND_OP_SUBTRACT;
  if (strcasecmp(op.c_str(), "RevSub") == 0) return VK_BLEND_OP_REVERSE_SUBTRACT;
  if (strcasecmp(op.c_str(), "Min") == 0) return VK_BLEND_OP_MIN;
  if (strcasecmp(op.c_str(), "Max") == 0) return VK_BLEND_OP_MAX;
  return VK_BLEND_OP_ADD;
}

VkCompareOp compareOp(const std::string& f) {
  static const std::map<std::string, VkCompareOp> table = {
      {"Less", VK_COMPARE_OP_LESS},       {"Greater", VK_COMPARE_OP_GREATER},
      {"LEqual", VK_COMPARE_OP_LESS_OR_EQUAL}, {"GEqual", VK_COMPARE_OP_GREATER_OR_EQUAL},
      {"Equal", VK_COMPARE_OP_EQUAL},     {"NotEqual", VK_COMPARE_OP_NOT_EQUAL},
      {"Always", VK_COMPARE_OP_ALWAYS},   {"Never", VK_COMPARE_OP_NEVER},
      {"Off", VK_COMPARE_OP_ALWAYS}};
  for (const auto& [name, op] : table)
    if (strcasecmp(name.c_str(), f.c_str()) == 0) return op;
  return VK_COMPARE_OP_LESS_OR_EQUAL;
}

VkCullModeFlags cullMode(const std::string& c) {
  if (strcasecmp(c.c_str(), "Off") == 0) return VK_CULL_MODE_NONE;
  if (strcasecmp(c.c_str(), "Front") == 0) return VK_CULL_MODE_FRONT_BIT;
  return VK_CULL_MODE_BACK_BIT;
}

VkColorComponentFlags colorMask(const std::string& mask) {
  VkColorComponentFlags flags = 0;
  for (char c : mask) {
    switch (std::toupper(static_cast<unsigned char>(c))) {
      case 'R': flags |= VK_COLOR_COMPONENT_R_BIT; break;
      case 'G': flags |= VK_COLOR_COMPONENT_G_BIT; break;
      case 'B': flags |= VK_COLOR_COMPONENT_B_BIT; break;
      case 'A': flags |= VK_COLOR_COMPONENT_A_BIT; break;
      default: break;
    }
  }
  return flags;
}

}  // namespace prism::runtime
