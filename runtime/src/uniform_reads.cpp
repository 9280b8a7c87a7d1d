#include "uniform_reads.h"

#include <map>
#include <utility>

namespace prism::runtime {
namespace {

// The few SPIR-V opcodes and enumerants the scan needs (SPIR-V 1.x, unified spec).
enum : uint32_t {
  kOpConstant = 43,
  kOpFunction = 54,
  kOpVariable = 59,
  kOpLoad = 61,
  kOpCopyMemory = 63,
  kOpAccessChain = 65,
  kOpInBoundsAccessChain = 66,
  kOpDecorate = 71,
  kDecorationBinding = 33,
  kDecorationDescriptorSet = 34,
  kStorageUniformConstant = 0,
  kStorageUniform = 2,
};

using Slot = std::pair<uint32_t, uint32_t>;  // (set, binding)

}  // namespace

std::set<std::string> uniformsRead(const std::vector<uint32_t>& spirv, const StageReflection& reflection) {
  std::map<uint32_t, uint32_t> sets, bindings, constants;
  std::map<uint32_t, uint32_t> storage;  // variable id -> storage class
  std::set<std::pair<uint32_t, uint32_t>> members;  // (variable, member index) selected
  std::set<uint32_t> whole;                         // variables read as a whole
  bool inFunctions = false;
  for (size_t at = 5; at < spirv.size();) {
    const uint32_t opcode = spirv[at] & 0xffff, count = spirv[at] >> 16;
    if (count == 0 || at + count > spirv.size()) break;  // malformed: stop, reporting what was found
    const uint32_t* w = &spirv[at];
    if (opcode == kOpFunction) inFunctions = true;
    if (opcode == kOpDecorate && count >= 4 && w[2] == kDecorationDescriptorSet) sets[w[1]] = w[3];
    if (opcode == kOpDecorate && count >= 4 && w[2] == kDecorationBinding) bindings[w[1]] = w[3];
    if (opcode == kOpConstant && count >= 4) constants[w[2]] = w[3];
    if (opcode == kOpVariable && count >= 4 && !inFunctions) storage[w[2]] = w[3];
    if (inFunctions && (opcode == kOpAccessChain || opcode == kOpInBoundsAccessChain) && count >= 5) {
      auto index = constants.find(w[4]);
      if (index != constants.end()) members.insert({w[3], index->second});
      else whole.insert(w[3]);
    }
    if (inFunctions && opcode == kOpLoad && count >= 4) whole.insert(w[3]);
    if (inFunctions && opcode == kOpCopyMemory && count >= 3) whole.insert(w[2]);
    at += count;
  }
  auto slotOf = [&](uint32_t variable) { return Slot{sets[variable], bindings[variable]}; };
  std::set<std::string> read;
  for (const auto& [variable, storageClass] : storage) {
    if (storageClass != kStorageUniform && storageClass != kStorageUniformConstant) continue;
    const Slot slot = slotOf(variable);
    for (const UniformBuffer& block : reflection.uniformBuffers) {
      if (Slot{block.set, block.binding} != slot || storageClass != kStorageUniform) continue;
      for (uint32_t i = 0; i < block.members.size(); ++i)
        if (whole.count(variable) || members.count({variable, i})) read.insert(block.members[i].name);
    }
    for (const TextureBinding& texture : reflection.textures)
      if (Slot{texture.set, texture.binding} == slot && whole.count(variable)) read.insert(texture.name);
  }
  return read;
}

}  // namespace prism::runtime
