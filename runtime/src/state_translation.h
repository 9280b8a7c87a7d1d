#pragma once
// ShaderLab render state (as the frame plan resolves it) in Vulkan's terms.
// Today the state is spelled as in ShaderLab and compared case-insensitively;
// typed render-state enums will make these switches.

#include <vulkan/vulkan.h>

#include <string>

namespace prism::runtime {

VkBlendFactor blendFactor(const std::string& factor);  // unknown: One
VkBlendOp blendOp(const std::string& op);               // unknown: Add
VkCompareOp compareOp(const std::string& function);     // ZTest; Off is Always; unknown: LEqual
VkCullModeFlags cullMode(const std::string& cull);      // unknown: Back
VkColorComponentFlags colorMask(const std::string& mask);

}  // namespace prism::runtime
