#include "prism/compiler/spirv_tools.h"

#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include <unordered_set>

namespace prism {
namespace {

constexpr spv_target_env kTarget = SPV_ENV_VULKAN_1_0;

// HLSL packs a cbuffer as D3D does (a float3 may follow a float in one
// 16-byte register: Unity's UnityTerrain block has one at offset 196), which
// is Vulkan's relaxed block layout: core in Vulkan 1.1, which the runtime
// requires (VK_KHR_relaxed_block_layout before).
spvtools::ValidatorOptions validatorOptions() {
  spvtools::ValidatorOptions options;
  options.SetRelaxBlockLayout(true);
  return options;
}

std::optional<std::vector<uint32_t>> run(spvtools::Optimizer& optimizer, const std::vector<uint32_t>& spirv,
                                         const char* what, const SourceLocation& where, DiagnosticList& diagnostics) {
  std::string messages;
  optimizer.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* text) {
    if (level <= SPV_MSG_ERROR) messages += std::string(text) + "\n";
  });
  std::vector<uint32_t> out;
  spvtools::OptimizerOptions options;
  options.set_validator_options(validatorOptions());
  if (!optimizer.Run(spirv.data(), spirv.size(), &out, options) || !messages.empty()) {
    diagnostics.error(where, std::string(what) + " failed: " + (messages.empty() ? "unknown error" : messages));
    return std::nullopt;
  }
  return out;
}

// Every BuiltIn a module decorates a variable or a block member with.
std::unordered_set<uint32_t> builtInsOf(const std::vector<uint32_t>& spirv) {
  constexpr uint32_t kOpDecorate = 71, kOpMemberDecorate = 72, kDecorationBuiltIn = 11;
  std::unordered_set<uint32_t> found;
  for (size_t at = 5; at < spirv.size();) {
    const uint32_t words = spirv[at] >> 16, opcode = spirv[at] & 0xffff;
    if (words == 0 || at + words > spirv.size()) break;
    if (opcode == kOpDecorate && words >= 4 && spirv[at + 2] == kDecorationBuiltIn) found.insert(spirv[at + 3]);
    if (opcode == kOpMemberDecorate && words >= 5 && spirv[at + 3] == kDecorationBuiltIn) found.insert(spirv[at + 4]);
    at += words;
  }
  return found;
}

}  // namespace

const char* optimizationLevelName(OptimizationLevel level) {
  switch (level) {
    case OptimizationLevel::None: return "none";
    case OptimizationLevel::Size: return "size";
    case OptimizationLevel::Performance: return "performance";
  }
  return "performance";
}

std::optional<OptimizationLevel> parseOptimizationLevel(const std::string& text) {
  if (text == "none" || text == "0") return OptimizationLevel::None;
  if (text == "size" || text == "s") return OptimizationLevel::Size;
  if (text == "performance" || text == "perf" || text.empty()) return OptimizationLevel::Performance;
  return std::nullopt;
}

std::optional<std::vector<uint32_t>> optimizeSpirv(const std::vector<uint32_t>& spirv, OptimizationLevel level,
                                                   const SourceLocation& where, DiagnosticList& diagnostics) {
  spvtools::Optimizer optimizer(kTarget);
  optimizer.RegisterLegalizationPasses();
  if (level == OptimizationLevel::Size) optimizer.RegisterSizePasses();
  if (level == OptimizationLevel::Performance) optimizer.RegisterPerformancePasses();
  return run(optimizer, spirv, "SPIR-V optimization", where, diagnostics);
}

std::optional<std::vector<uint32_t>> stripSpirv(const std::vector<uint32_t>& spirv, bool stripDebugInfo,
                                                const SourceLocation& where, DiagnosticList& diagnostics) {
  spvtools::Optimizer optimizer(kTarget);
  optimizer.RegisterPass(spvtools::CreateStripReflectInfoPass());
  if (stripDebugInfo) optimizer.RegisterPass(spvtools::CreateStripDebugInfoPass());
  return run(optimizer, spirv, "SPIR-V stripping", where, diagnostics);
}

std::optional<std::vector<uint32_t>> dropUnconsumedOutputs(const std::vector<uint32_t>& vertex,
                                                           const std::set<uint32_t>& consumed,
                                                           const SourceLocation& where, DiagnosticList& diagnostics) {
  // The passes keep pointers to these sets until the optimizer has run.
  std::unordered_set<uint32_t> liveLocations(consumed.begin(), consumed.end());
  std::unordered_set<uint32_t> liveBuiltIns = builtInsOf(vertex);
  spvtools::Optimizer optimizer(kTarget);
  optimizer.RegisterPass(spvtools::CreateEliminateDeadOutputStoresPass(&liveLocations, &liveBuiltIns))
      .RegisterPass(spvtools::CreateAggressiveDCEPass())
      .RegisterPass(spvtools::CreateRemoveUnusedInterfaceVariablesPass())
      .RegisterPass(spvtools::CreateDeadVariableEliminationPass());
  return run(optimizer, vertex, "Removing unconsumed vertex outputs", where, diagnostics);
}

bool validateSpirv(const std::vector<uint32_t>& spirv, const SourceLocation& where, DiagnosticList& diagnostics) {
  spvtools::SpirvTools tools(kTarget);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&, const char* text) {
    messages += std::string(text) + "\n";
  });
  if (tools.Validate(spirv.data(), spirv.size(), validatorOptions())) return true;
  if (!messages.empty() && messages.back() == '\n') messages.pop_back();
  diagnostics.error(where, "spirv-val rejected the SPIR-V: " + messages);
  return false;
}

std::string spirvToolsVersion() { return spvSoftwareVersionDetailsString(); }

}  // namespace prism
