#pragma once
// The procedural sky, drawn first behind everything: a full-screen triangle
// with the embedded sky shader (runtime/shaders/ProceduralSky.shader, built
// with the runtime), no vertex input, no depth test or write.

#include <array>
#include <optional>

#include "descriptors.h"
#include "pipeline_cache.h"
#include "prism/diagnostics/diagnostic.h"
#include "prism/runtime/frame_plan.h"
#include "prism/runtime/gpu_resources.h"
#include "prism/runtime/render_target.h"
#include "prism/scene/scene.h"
#include "prism/runtime/shader_library.h"

namespace prism::runtime {

// The sky shader linked into the runtime; nullopt, with diagnostics, if it does not load.
std::optional<LoadedShader> loadSkyShader(DiagnosticList& diagnostics);

class SkyPass {
 public:
  // This frame's uniforms and descriptor sets, from `pool`; throws vk::Error.
  SkyPass(vk::Context& context, const LoadedShader& sky, PipelineCache& pipelines, const vk::RenderTarget& target,
          const scene::Scene& scene, const FramePlan& plan, VkDescriptorPool pool);

  void record(VkCommandBuffer commands) const;

 private:
  ProgramPipelines* program_ = nullptr;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  vk::Buffer uniforms_;
  std::array<VkDescriptorSet, kStageSets> sets_{};
};

}  // namespace prism::runtime
