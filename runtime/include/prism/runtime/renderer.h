#pragma once
// Renders scenes with Unity's forward path on Vulkan: executes the frame plan
// (frame_plan.h) with pipelines, descriptor layouts and uniform contents taken
// from each variant's reflection. A Renderer keeps the device, the shaders and
// the pipelines from frame to frame; renderScene is one frame with a
// Renderer of its own.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "prism/diagnostics/diagnostic.h"
#include "prism/runtime/frame_plan.h"
#include "prism/runtime/shader_library.h"
#include "prism/runtime/vulkan_context.h"
#include "prism/scene/image.h"
#include "prism/scene/sampling.h"
#include "prism/scene/scene.h"

namespace prism::runtime {

// What stays for the Renderer's life.
struct RendererOptions {
  // Embedded first, then NAME.manifest.json in the manifest folder, then the
  // provider (tools only; without one a missing shader is an error).
  ShaderSources shaders;
  vk::ContextOptions device;
};

// What one frame asks for.
struct RenderOptions {
  PlanOptions plan;
  bool floatTarget = false;  // RGBA32F instead of 8 bits, for numerical checks
  // The falloff table (docs/SHADERLIB.md): texels and their storage precision.
  int falloffTableSize = 1024;
  scene::TexelPrecision falloffPrecision = scene::TexelPrecision::Float32;
};

struct DrawInfo {
  std::vector<std::string> objects;
  std::string shader;
  size_t pass = 0;
  std::string lightMode;
  std::vector<std::string> keywords;  // of the variant drawn
  bool exactVariant = true;
  std::string blend;  // "Off", "SrcFactor DstFactor" or "Src Dst, SrcAlpha DstAlpha" (separate alpha)
  std::string blendOp;  // "Add", or "Color, Alpha" when they differ
  bool zWrite = true;
  std::string zTest;      // "LEqual", ...
  std::string cull;       // "Back", "Front", "Off"
  std::string colorMask;  // "RGBA", "0", ...
  std::string queue;      // the SubShader's Queue tag as written ("Geometry" without one)
  int queueNumber = 2000;  // its render queue
  std::string offset;     // "Off" or "factor, units"
  std::string stencil;    // "Off" or "Ref 1 ReadMask 255 WriteMask 255 Comp Always Pass Replace Fail Keep ZFail Keep"
  bool alphaToMask = false;
  std::string light;  // the pixel light's name, if any
  // What the draw set: every uniform by name (matrices as 16 numbers, column
  // by column) and every texture, as "file PATH", "default white",
  // "light cookie LIGHT", ...
  std::map<std::string, std::vector<double>> uniforms;
  std::map<std::string, std::string> textures;
};

struct VariantUse {
  std::string shader;
  size_t pass = 0;
  std::string lightMode;
  std::vector<std::string> keywords;
  size_t draws = 0;
};

struct FrameStats {
  size_t drawCalls = 0;
  size_t batches = 0;
  size_t savedByBatching = 0;
  std::map<std::string, size_t> drawsPerLightMode;
  size_t pipelinesBound = 0;  // pipeline changes while drawing
  std::vector<VariantUse> variantsUsed;
  LightingCounts lights;
  std::vector<std::string> fallbacks;
  std::map<int, size_t> drawsPerQueue;         // draws by render queue number
  std::vector<PassesNotDrawn> passesNotDrawn;  // ShadowCaster, VertexLM, ... (frame_plan.h)
  std::vector<PlanWarning> uniformWarnings;  // uniforms nobody sets (engine_uniforms.h)
  std::string device;
};

struct RenderResult {
  scene::Image image;  // as the target holds it: gamma-space values, or linear for float targets
  FrameStats stats;
  std::vector<DrawInfo> draws;
  // Raised since the previous frame: failures, and performance warnings
  // (vk::ValidationLog says which is which).
  std::vector<std::string> validationMessages;
  std::vector<std::string> validationWarnings;
  // The device's VkPhysicalDeviceLimits::subTexelPrecisionBits: how finely it
  // places a bilinear sample between texels (the reference's allowance for it).
  uint32_t subTexelPrecisionBits = 0;
};

// A frame that has been drawn, to draw again while its resources live: frame
// debugging (the target after each draw) and benchmarks (time per frame).
class FrameReplay {
 public:
  virtual ~FrameReplay() = default;
  virtual size_t drawCount() const = 0;
  // Clears, draws the sky and the first `draws` draws, and reads the target
  // back. A Vulkan failure ends the render with an error diagnostic.
  virtual scene::Image draw(size_t draws) = 0;
  // The depth buffer as the last draw() left it: one value per pixel, rows
  // top to bottom, 0 near and 1 the far plane (where nothing was drawn).
  virtual std::vector<float> depth() = 0;
};
using FrameInspector = std::function<void(FrameReplay& frame)>;

class Renderer {
 public:
  // The device is opened with the first frame, after its shaders are found.
  explicit Renderer(RendererOptions options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // One frame of `scene`. `inspect`, if given, is called with the frame once
  // it has been drawn.
  std::optional<RenderResult> render(const scene::Scene& scene, const RenderOptions& options,
                                     DiagnosticList& diagnostics, const FrameInspector& inspect = {});

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// One frame with a Renderer made for it.
std::optional<RenderResult> renderScene(const scene::Scene& scene, const RendererOptions& renderer,
                                        const RenderOptions& options, DiagnosticList& diagnostics);

}  // namespace prism::runtime
