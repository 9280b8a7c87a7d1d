#pragma once
// Pipelines kept for the Renderer's life: per variant (its two blobs) the
// shader modules, descriptor set layouts and pipeline layout, all from
// reflection, and per pipeline key (pipeline_key.h) a graphics pipeline; the
// driver's pipeline cache shares work between them.

#include <array>
#include <map>
#include <string>
#include <unordered_map>

#include "descriptors.h"
#include "pipeline_key.h"
#include "prism/runtime/frame_plan.h"
#include "prism/runtime/gpu_resources.h"
#include "prism/runtime/render_target.h"
#include "prism/runtime/shader_library.h"

namespace prism::runtime {

struct ProgramPipelines {
  vk::ShaderModule vertex, fragment;
  std::array<vk::DescriptorSetLayout, kStageSets> sets;
  vk::PipelineLayout layout;
  std::array<const StageReflection*, kStageSets> reflection{};
  bool reversedClipDepth = false;  // the viewport maps clip z 1..0 to depth 0..1
  std::unordered_map<PipelineKey, vk::Pipeline, PipelineKey::Hash> pipelines;

  std::array<VkDescriptorSetLayout, kStageSets> setLayouts() const { return {sets[0].handle(), sets[1].handle()}; }
};

class PipelineCache {
 public:
  explicit PipelineCache(vk::Context& context);

  // The program of this variant, made on first use. The shader holding the
  // blobs must outlive the cache.
  ProgramPipelines& program(const LoadedShader& shader, const manifest::Variant& variant);
  // The pipeline for `state` into `target`; throws vk::Error.
  VkPipeline pipeline(ProgramPipelines& program, const PipelineState& state, bool mirrored,
                      const vk::RenderTarget& target);

 private:
  vk::Context& context_;
  vk::PipelineCache driverCache_;
  std::map<std::string, ProgramPipelines> programs_;  // by the blobs' hashes
};

}  // namespace prism::runtime
