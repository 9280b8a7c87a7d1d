#include "prism/compiler/spirv_tools.h"

#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include <string_view>
#include <unordered_set>

namespace prism {
namespace {

constexpr spv_target_env kTarget = SPV_ENV_VULKAN_1_0;

// HLSL packs a cbuffer as D3D does (a float3 may follow a float in one
// 16-byte register: Unity's UnityTerrain block has one at offset 196), which
// is Vulkan's relaxed block layout: core in Vulkan 1.1, which the runtime
// requires (VK_KHR_relaxed_block_layout before).
//
// Friendly names (%_Color rather than %42) take a third of a validation, a
// pass over the whole module to name every id, and only a message shows them:
// modules are validated without them, and one that fails again with them.
spvtools::ValidatorOptions validatorOptions(bool friendlyNames) {
  spvtools::ValidatorOptions options;
  options.SetRelaxBlockLayout(true);
  options.SetFriendlyNames(friendlyNames);
  return options;
}

// Appends one message of SPIRV-Tools' to `messages`, a line (or, for a
// validation problem, its two lines) each, without a newline at the end.
void appendMessage(std::string& messages, std::string_view text) {
  while (!text.empty() && text.back() == '\n') text.remove_suffix(1);
  if (!messages.empty()) messages += '\n';
  messages += text;
}

// Each problem spirv-val finds, in friendly names; empty when the module is valid.
std::string validationProblems(const std::vector<uint32_t>& spirv) {
  spvtools::SpirvTools tools(kTarget);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&, const char* text) {
    appendMessage(messages, text);
  });
  if (tools.Validate(spirv.data(), spirv.size(), validatorOptions(true))) return "";
  return messages.empty() ? "unknown error" : messages;
}

// Whether the optimizer validates the module it is given first. The strip's
// input need not be checked again: the optimizer made it from a module it had
// validated, and the stripped module is validated next (validateSpirv).
enum class InputCheck { Validate, AlreadyValid };

std::optional<std::vector<uint32_t>> run(spvtools::Optimizer& optimizer, const std::vector<uint32_t>& spirv,
                                         InputCheck check, const char* what, const SourceLocation& where,
                                         DiagnosticList& diagnostics) {
  std::string messages;
  optimizer.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* text) {
    if (level <= SPV_MSG_ERROR) appendMessage(messages, text);
  });
  std::vector<uint32_t> out;
  spvtools::OptimizerOptions options;
  options.set_run_validator(check == InputCheck::Validate);
  options.set_validator_options(validatorOptions(false));
  if (optimizer.Run(spirv.data(), spirv.size(), &out, options) && messages.empty()) return out;
  if (check == InputCheck::Validate)
    if (std::string named = validationProblems(spirv); !named.empty()) messages = std::move(named);
  diagnostics.error(where, std::string(what) + " failed: " + (messages.empty() ? "unknown error" : messages));
  return std::nullopt;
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
  return run(optimizer, spirv, InputCheck::Validate, "SPIR-V optimization", where, diagnostics);
}

std::optional<std::vector<uint32_t>> stripSpirv(const std::vector<uint32_t>& spirv, bool stripDebugInfo,
                                                const SourceLocation& where, DiagnosticList& diagnostics) {
  spvtools::Optimizer optimizer(kTarget);
  optimizer.RegisterPass(spvtools::CreateStripReflectInfoPass());
  if (stripDebugInfo) optimizer.RegisterPass(spvtools::CreateStripDebugInfoPass());
  return run(optimizer, spirv, InputCheck::AlreadyValid, "SPIR-V stripping", where, diagnostics);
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
  return run(optimizer, vertex, InputCheck::Validate, "Removing unconsumed vertex outputs", where, diagnostics);
}

bool validateSpirv(const std::vector<uint32_t>& spirv, const SourceLocation& where, DiagnosticList& diagnostics) {
  spvtools::SpirvTools tools(kTarget);
  tools.SetMessageConsumer([](spv_message_level_t, const char*, const spv_position_t&, const char*) {});
  if (tools.Validate(spirv.data(), spirv.size(), validatorOptions(false))) return true;
  diagnostics.error(where, "spirv-val rejected the SPIR-V: " + validationProblems(spirv));
  return false;
}

std::string spirvToolsVersion() { return spvSoftwareVersionDetailsString(); }

}  // namespace prism
