#pragma once
// Renders a scene with Unity's forward path on Vulkan: executes the frame
// plan (frame_plan.h) with pipelines, descriptor layouts and uniform contents
// taken from each variant's reflection.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/compile_pipeline.h"
#include "prism/diagnostics/diagnostic.h"
#include "prism/runtime/frame_plan.h"
#include "prism/scene/image.h"
#include "prism/scene/scene.h"
#include "prism/runtime/vulkan_context.h"
#include "prism/scene/sampling.h"

namespace prism::runtime {

struct RenderOptions {
  EmbeddedShaders embeddedShaders;                // tried first (shader_library.h)
  std::optional<std::string> manifestDirectory;  // then NAME.manifest.json here; else shaders compile on the fly
  CompileOptions compile;                         // for compiling on the fly
  vk::ContextOptions device;
  PlanOptions plan;
  bool floatTarget = false;  // RGBA32F instead of 8 bits, for numerical checks
  bool frameDebug = false;   // also keep the target after every draw
  int timedFrames = 0;       // draw the frame this many more times and time each (benchmarks)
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
  std::string blend;  // "Off" or "SrcFactor DstFactor"
  bool zWrite = true;
  std::string light;  // the pixel light's name, if any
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
  std::string device;
};

struct RenderResult {
  scene::Image image;  // as the target holds it: gamma-space values, or linear for float targets
  FrameStats stats;
  std::vector<DrawInfo> draws;
  std::vector<scene::Image> afterEachDraw;  // with frameDebug
  std::vector<std::string> validationMessages;
  // With timedFrames: seconds per frame (record, submit, wait for the GPU, read back).
  std::vector<double> frameSeconds;
};

std::optional<RenderResult> renderScene(const scene::Scene& scene, const RenderOptions& options,
                                        DiagnosticList& diagnostics);

}  // namespace prism::runtime
