#include "prism/runtime/renderer.h"

#include <algorithm>
#include <array>

#include "frame_resources.h"
#include "frame_stats.h"
#include "pipeline_cache.h"
#include "pipeline_key.h"
#include "sky_pass.h"
#include "texture_cache.h"
#include "prism/runtime/render_target.h"
#include "prism/scene/color_space.h"

namespace prism::runtime {
namespace {

// One frame's recorded work, drawn on demand: once for the result, and again
// for a FrameInspector.
class RecordedFrame final : public FrameReplay {
 public:
  RecordedFrame(vk::Context& context, vk::RenderTarget& target, const scene::Scene& scene, const SkyPass* sky,
                const FrameResources& resources)
      : context_(context), target_(target), scene_(scene), sky_(sky), resources_(resources) {}

  size_t drawCount() const override { return resources_.draws().size(); }
  scene::Image draw(size_t drawCount) override;
  std::vector<float> depth() override { return target_.readbackDepth(); }
  size_t pipelinesBound() const { return pipelinesBound_; }

 private:
  vk::Context& context_;
  vk::RenderTarget& target_;
  const scene::Scene& scene_;
  const SkyPass* sky_;
  const FrameResources& resources_;
  size_t pipelinesBound_ = 0;
};

scene::Image RecordedFrame::draw(size_t drawCount) {
  const scene::Vec4 bg = scene_.camera.background;
  const bool linearTarget = scene_.colorSpace == scene::ColorSpace::Linear;
  const std::array<float, 4> clear = {
      float(linearTarget ? scene::srgbToLinear(bg.x) : bg.x), float(linearTarget ? scene::srgbToLinear(bg.y) : bg.y),
      float(linearTarget ? scene::srgbToLinear(bg.z) : bg.z), float(bg.w)};
  const std::vector<BoundDraw>& draws = resources_.draws();
  pipelinesBound_ = 0;
  context_.submitAndWait([&](VkCommandBuffer cmd) {
    target_.begin(cmd, clear);
    if (sky_) sky_->record(cmd);
    VkPipeline current = VK_NULL_HANDLE;
    for (size_t i = 0; i < drawCount && i < draws.size(); ++i) {
      const BoundDraw& b = draws[i];
      if (b.pipeline != current) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, b.pipeline);
        current = b.pipeline;
        ++pipelinesBound_;
      }
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, b.program->layout.handle(), 0, kStageSets,
                              b.sets.data(), 0, nullptr);
      const VkDeviceSize offset = 0;
      const VkBuffer vertexBuffer = b.mesh->vertices.handle();
      vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
      vkCmdBindIndexBuffer(cmd, b.mesh->indices.handle(), 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(cmd, b.mesh->indexCount, 1, 0, 0, 0);
    }
    target_.end(cmd);
  });
  const vk::Pixels pixels = target_.readback();
  scene::Image image;
  image.width = static_cast<int>(pixels.width);
  image.height = static_cast<int>(pixels.height);
  if (!pixels.rgba32f.empty()) {
    image.pixels = pixels.rgba32f;
  } else {
    image.pixels.resize(pixels.rgba8.size());
    for (size_t i = 0; i < pixels.rgba8.size(); ++i) image.pixels[i] = pixels.rgba8[i] / 255.0f;
  }
  return image;
}


}  // namespace

// Declared so that what points into an earlier member goes first: pipelines
// hold the shaders' reflection, and every Vulkan object goes before the device.
struct Renderer::State {
  RendererOptions options;
  std::map<scene::ColorSpace, std::unique_ptr<ShaderCache>> shaders;  // a provider builds per colour space
  std::optional<LoadedShader> sky;
  std::unique_ptr<vk::Context> context;
  std::unique_ptr<PipelineCache> pipelines;
  std::unique_ptr<vk::RenderTarget> target;
  TargetShape targetShape;

  ShaderCache& shadersFor(scene::ColorSpace space) {
    auto& cache = shaders[space];
    if (!cache) cache = std::make_unique<ShaderCache>(options.shaders, space);
    return *cache;
  }

  // Kept while frames keep their size and format.
  vk::RenderTarget& targetFor(const scene::Scene& scene, vk::ColorFormat format) {
    const TargetShape shape{static_cast<int>(format), static_cast<uint32_t>(scene.width), static_cast<uint32_t>(scene.height)};
    if (!target || shape.format != targetShape.format || shape.width != targetShape.width ||
        shape.height != targetShape.height) {
      target.reset();
      target = std::make_unique<vk::RenderTarget>(*context, shape.width, shape.height, format);
      targetShape = shape;
    }
    return *target;
  }
};

Renderer::Renderer(RendererOptions options) : state_(std::make_unique<State>()) {
  state_->options = std::move(options);
}

Renderer::~Renderer() = default;

std::optional<RenderResult> Renderer::render(const scene::Scene& scene, const RenderOptions& options,
                                             DiagnosticList& diagnostics, const FrameInspector& inspect) {
  State& state = *state_;
  std::optional<SceneMeshes> sceneMeshes = loadSceneMeshes(scene, diagnostics);
  if (!sceneMeshes) return std::nullopt;
  auto plan = planFrame(scene, sceneMeshes->infos, state.shadersFor(scene.colorSpace), options.plan, diagnostics);
  if (!plan) return std::nullopt;
  for (const PlannedDraw& draw : plan->draws)
    if (draw.loaded->colorSpace != scene.colorSpace) {
      diagnostics.error({scene.file, 0, 0}, "shader '" + draw.loaded->name + "' was compiled for " +
                                                scene::colorSpaceName(draw.loaded->colorSpace) +
                                                " space but the scene is " + scene::colorSpaceName(scene.colorSpace));
      return std::nullopt;
    }

  if (!state.context) state.context = vk::Context::create(state.options.device, diagnostics);
  if (!state.context) return std::nullopt;
  vk::Context& context = *state.context;
  for (const PlannedDraw& draw : plan->draws)
    if (draw.loaded->halfPrecision && !context.float16Shaders()) {
      diagnostics.error({scene.file, 0, 0}, "shader '" + draw.loaded->name + "' was compiled with --half but device '" +
                                                context.deviceName() + "' has no shaderFloat16");
      return std::nullopt;
    }
  // A skybox material replaces the procedural sky as the background.
  const bool proceduralBackground = scene.ambient.sky && !scene.skybox;
  if (proceduralBackground && !state.sky) {
    state.sky = loadSkyShader(diagnostics);
    if (!state.sky) return std::nullopt;
  }

  RenderResult result;
  const bool ok = vk::guarded(diagnostics, [&] {
    if (!state.pipelines) state.pipelines = std::make_unique<PipelineCache>(context);
    const vk::ColorFormat format = options.floatTarget ? vk::ColorFormat::Rgba32Float
                                   : scene.colorSpace == scene::ColorSpace::Linear ? vk::ColorFormat::Rgba8Srgb
                                                                                    : vk::ColorFormat::Rgba8Unorm;
    vk::RenderTarget& target = state.targetFor(scene, format);
    TextureCache textures(context, scene, std::max(options.falloffTableSize, 1), options.falloffPrecision, diagnostics);
    const FrameResources resources(context, scene, *plan, sceneMeshes->meshes, *state.pipelines, target, textures);
    std::optional<SkyPass> sky;
    if (proceduralBackground) sky.emplace(context, *state.sky, *state.pipelines, target, scene, *plan, resources.pool());
    RecordedFrame frame(context, target, scene, sky ? &*sky : nullptr, resources);
    result.image = frame.draw(frame.drawCount());
    result.stats.pipelinesBound = frame.pipelinesBound();
    if (inspect) inspect(frame);
  });
  result.validationMessages = context.validationMessages();
  result.validationWarnings = context.validationWarnings();
  context.clearValidationMessages();
  if (!ok) return std::nullopt;
  result.stats.device = context.deviceName();
  result.subTexelPrecisionBits = context.properties().limits.subTexelPrecisionBits;
  describeFrame(scene, *plan, result.stats, result.draws);
  return result;
}

std::optional<RenderResult> renderScene(const scene::Scene& scene, const RendererOptions& renderer,
                                        const RenderOptions& options, DiagnosticList& diagnostics) {
  Renderer once(renderer);
  return once.render(scene, options, diagnostics);
}

}  // namespace prism::runtime
