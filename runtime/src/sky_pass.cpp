#include "sky_pass.h"

#include <algorithm>
#include <vector>

#include "prism/scene/procedural_sky.h"
#include "prism/runtime/uniform_writer.h"
#include "prism_runtime_shaders.h"

namespace prism::runtime {

std::optional<LoadedShader> loadSkyShader(DiagnosticList& diagnostics) {
  const EmbeddedShader* sky = prism_runtime_shaders().find("ProceduralSky.manifest.json");
  if (!sky) {
    diagnostics.error({}, "the runtime was built without its sky shader");
    return std::nullopt;
  }
  return loadEmbeddedShader(*sky, diagnostics);
}

SkyPass::SkyPass(vk::Context& context, const LoadedShader& sky, PipelineCache& pipelines,
                 const vk::RenderTarget& target, const scene::Scene& scene, const FramePlan& plan,
                 VkDescriptorPool pool) {
  const manifest::Pass& pass = sky.passes.at(0);
  program_ = &pipelines.program(sky, pass.variants.at(0));
  PlannedDraw background;
  background.state.zWrite = false;
  background.state.zTest = manifest::CompareFunction::Always;
  background.state.cull = manifest::CullMode::Off;
  pipeline_ = pipelines.pipeline(*program_, background.state, false, target);

  // Uniforms: only the fragment stage reads any.
  const scene::ProceduralSky& s = *scene.ambient.sky;
  scene::Vec3 sunDirection, sunColor;
  scene::skySun(scene, sunDirection, sunColor);
  const bool gammaOutput = scene.colorSpace == scene::ColorSpace::Gamma;
  const StageReflection& fragment = *program_->reflection[1];
  std::vector<uint8_t> bytes;
  VkDeviceSize size = 16;
  for (const UniformBuffer& block : fragment.uniformBuffers) {
    UniformWriter writer(block);
    writer.setMatrix("_InverseViewProjection", scene::inverse(plan.projection * plan.view));
    auto linear = [&](scene::Vec3 c) { return std::vector<double>{c.x, c.y, c.z}; };
    writer.set("_SkyZenith", linear(s.zenith));
    writer.set("_SkyHorizon", linear(s.horizon));
    writer.set("_SkyGround", linear(s.ground));
    writer.set("_SunDirection", linear(sunDirection));
    writer.set("_SunColor", linear(sunColor));
    writer.set("_SunSize", {s.sunSize});
    writer.set("_SunIntensity", {s.sunIntensity});
    writer.set("_Exposure", {s.exposure * scene.ambient.intensity});
    writer.set("_GammaOutput", {gammaOutput ? 1.0 : 0.0});
    bytes = writer.bytes();
    size = std::max<VkDeviceSize>(block.size, 16);
  }
  uniforms_ = vk::Buffer(context, size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryKind::HostVisible);
  if (!bytes.empty()) uniforms_.upload(bytes.data(), bytes.size());
  sets_ = allocateSets(context.device(), pool, program_->setLayouts());
  for (const UniformBuffer& block : fragment.uniformBuffers) {
    const VkDescriptorBufferInfo info{uniforms_.handle(), 0, size};
    const VkWriteDescriptorSet write = uniformBufferWrite(sets_[1], block.binding, &info);
    vkUpdateDescriptorSets(context.device(), 1, &write, 0, nullptr);
  }
}

void SkyPass::record(VkCommandBuffer cmd) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, program_->layout.handle(), 0, kStageSets, sets_.data(),
                          0, nullptr);
  vkCmdDraw(cmd, 3, 1, 0, 0);
}

}  // namespace prism::runtime
