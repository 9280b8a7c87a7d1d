// SPIRV-Tools as the compiler uses it: modules are validated without
// friendly names, which only a message needs, so a module that fails must
// still be reported with its ids named as spirv-val names them.

#include <gtest/gtest.h>

#include <spirv-tools/libspirv.hpp>

#include "prism/compiler/spirv_tools.h"

namespace prism {
namespace {

// A fragment shader that adds two integers with OpFAdd.
constexpr const char* kAddsIntegersAsFloats = R"(
               OpCapability Shader
               OpMemoryModel Logical GLSL450
               OpEntryPoint Fragment %main "main"
               OpExecutionMode %main OriginUpperLeft
               OpName %main "main"
               OpName %brightness "brightness"
       %void = OpTypeVoid
   %function = OpTypeFunction %void
      %float = OpTypeFloat 32
        %int = OpTypeInt 32 1
      %int_1 = OpConstant %int 1
       %main = OpFunction %void None %function
      %entry = OpLabel
 %brightness = OpFAdd %float %int_1 %int_1
               OpReturn
               OpFunctionEnd
)";

const std::string kProblem =
    "Expected arithmetic operands to be of Result Type: FAdd operand index 2\n"
    "  %brightness = OpFAdd %float %int_1 %int_1";

std::vector<uint32_t> assemble(const char* text) {
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
  std::vector<uint32_t> words;
  EXPECT_TRUE(tools.Assemble(text, &words));
  return words;
}

std::vector<std::string> messages(const DiagnosticList& diagnostics) {
  std::vector<std::string> out;
  for (const Diagnostic& d : diagnostics) out.push_back(formatDiagnostic(d));
  return out;
}

TEST(SpirvTools, ValidationNamesTheIdsOfAModuleThatFails) {
  DiagnosticList diagnostics;
  EXPECT_FALSE(validateSpirv(assemble(kAddsIntegersAsFloats), {"lit.shader", 3, 1}, diagnostics));
  EXPECT_EQ(messages(diagnostics),
            std::vector<std::string>{"lit.shader:3:1: error: spirv-val rejected the SPIR-V: " + kProblem});
}

TEST(SpirvTools, TheOptimizerRefusesAnInvalidModuleNamingItsIds) {
  DiagnosticList diagnostics;
  EXPECT_FALSE(optimizeSpirv(assemble(kAddsIntegersAsFloats), OptimizationLevel::Performance, {"lit.shader", 3, 1},
                             diagnostics));
  EXPECT_EQ(messages(diagnostics),
            std::vector<std::string>{"lit.shader:3:1: error: SPIR-V optimization failed: " + kProblem});
}

TEST(SpirvTools, AValidModuleIsOptimizedStrippedAndValidated) {
  std::string valid = kAddsIntegersAsFloats;
  valid.replace(valid.find("%int_1 %int_1"), 13, "%float_1 %float_1");
  const std::string constant = "OpConstant %int 1";
  valid.replace(valid.find(constant), constant.size(), constant + "\n%float_1 = OpConstant %float 1");
  DiagnosticList diagnostics;
  const auto optimized = optimizeSpirv(assemble(valid.c_str()), OptimizationLevel::Performance, {}, diagnostics);
  ASSERT_TRUE(optimized) << testing::PrintToString(messages(diagnostics));
  const auto stripped = stripSpirv(*optimized, true, {}, diagnostics);
  ASSERT_TRUE(stripped) << testing::PrintToString(messages(diagnostics));
  EXPECT_TRUE(validateSpirv(*stripped, {}, diagnostics));
  EXPECT_TRUE(diagnostics.empty()) << testing::PrintToString(messages(diagnostics));
}

}  // namespace
}  // namespace prism
