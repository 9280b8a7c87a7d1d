#pragma once
// The CPU reference renderer: the scene model (runtime/scene.h) drawn in
// double precision with the shader library's standard lighting model,
// written from docs/SHADERLIB.md and docs/SCENE.md, sharing no code with the
// GPU path beyond the scene model, light assignment, meshes, images and math.
//
// It draws what the forward renderer draws, in the same way: per object, front
// to back, a ForwardBase pass (main directional light, vertex lights computed
// per vertex and interpolated, ambient + SH lights per pixel) and one additive
// ForwardAdd pass per further pixel light, each triangle rasterized by the
// Vulkan rules (rasterizer.h) with its depth test.
//
// Two sets of approximations (docs/VALIDATION.md):
//  - same model: what the variants compute: lights assigned to pixel, vertex
//    and SH roles with their transition weights as the runtime assigns them,
//    the falloff read from the 1024-texel table, the sky's SH from 2048
//    directions; a GPU variant must match this to a few 1/255;
//  - ground truth: every enabled light evaluated per pixel with the BRDF at
//    full weight and the exact falloff f(t); the ambient is still L2 SH (exact
//    for a flat colour), the sky's projected from 65536 directions. The
//    difference to the same model is what the approximations cost.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "prism/diagnostics/diagnostic.h"
#include "prism/reference/coverage.h"
#include "prism/reference/rasterizer.h"
#include "prism/reference/standard_material.h"
#include "prism/reference/unity_material.h"
#include "prism/scene/math.h"
#include "prism/scene/scene.h"
#include "prism/scene/skybox.h"

namespace prism::reference {

struct LightingApproximations {
  bool assignLights = true;   // false: every light per pixel at weight 1, no vertex or SH lights
  bool falloffLookup = true;  // false: f(t) exactly
  int falloffTableSize = 1024;
  int skySamples = 2048;      // directions the sky is projected into SH from

  static LightingApproximations sameModel() { return {}; }
  static LightingApproximations groundTruth() { return {false, false, 1024, 65536}; }
};

enum class DepthTest { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

struct PassState {
  bool additive = false;  // Blend One One; else opaque
  bool zWrite = true;
  DepthTest zTest = DepthTest::LessEqual;
  CullMode cull = CullMode::Back;
};

struct ReferenceOptions {
  LightingApproximations lighting = LightingApproximations::sameModel();
  int subpixelBits = 8;  // the device's (lavapipe: 8)
  // Added to the coordinates of every material texture sample, in texels of
  // that texture (x, y): what a GPU's sub-texel rounding may move them by
  // (texel_edges.h).
  std::array<double, 2> texelShift = {0, 0};
  // Where fragments' attributes are evaluated, relative to the pixel centres,
  // in pixels (RasterState::attributeOffset).
  std::array<double, 2> attributeOffset = {0, 0};
  PassState basePass{false, true, DepthTest::LessEqual, CullMode::Back};
  PassState addPass{true, false, DepthTest::LessEqual, CullMode::Back};
};

struct ReferenceImage {
  int width = 0, height = 0;
  scene::ColorSpace colorSpace = scene::ColorSpace::Gamma;
  // Per pixel (row 0 at the top), what an RGBA32F target holds after the frame:
  // the shader's output summed over passes, gamma-space values in a gamma scene,
  // linear in a linear one; unclamped.
  std::vector<scene::Vec3> color;
  Coverage coverage;

  scene::Vec3 at(int x, int y) const { return color[static_cast<size_t>(y) * width + x]; }
};

// `materials[i]` is scene.objects[i]'s, every object in the tutorial's
// standard model. Null with diagnostics when a mesh or a cookie cannot be read.
std::optional<ReferenceImage> renderReference(const scene::Scene& scene, const std::vector<StandardMaterial>& materials,
                                              const ReferenceOptions& options, DiagnosticList& diagnostics);

// A scene's meshes, lights (their cookies), reflection probe and skybox,
// read once, with the order its objects are drawn in: a scene drawn several
// times (texel_precision.h) reads its files once. It refers to the scene and
// the materials it was loaded with, which must outlive it.
class LoadedReferenceScene {
 public:
  // `materials[i]` is scene.objects[i]'s. Null with diagnostics when a mesh, a
  // cookie or a skybox texture cannot be read.
  static std::optional<LoadedReferenceScene> load(const scene::Scene& scene,
                                                  const std::vector<ReferenceMaterial>& materials,
                                                  DiagnosticList& diagnostics);
  LoadedReferenceScene(LoadedReferenceScene&&) noexcept;
  LoadedReferenceScene& operator=(LoadedReferenceScene&&) noexcept;
  ~LoadedReferenceScene();

  // The frame as renderReference below draws it.
  ReferenceImage render(const ReferenceOptions& options) const;

 private:
  struct Parts;
  explicit LoadedReferenceScene(std::unique_ptr<const Parts> parts);
  std::unique_ptr<const Parts> parts_;
};

// Each object in its own model (unity_material.h): the tutorial's, Unity's
// Standard (ForwardBase and ForwardAdd, as above, with Unity 5.4's formulas
// and the reflection probe), the legacy surface shaders' Lambert and
// BlinnPhong (ForwardBase and ForwardAdd), unlit or vertex-lit (one pass); objects sorted
// by queue, the opaque queues (≤ 2500) front to back and the later ones back
// to front; each pass blended as its material says. The background is the
// clear colour, the procedural sky or the scene's skybox where
// referenceDrawsSkybox says the reference draws it (else the clear colour).
std::optional<ReferenceImage> renderReference(const scene::Scene& scene, const std::vector<ReferenceMaterial>& materials,
                                              const ReferenceOptions& options, DiagnosticList& diagnostics);

// Skybox/Cubemap and Skybox/6 Sided, whose colour along each view ray is
// scene/skybox.h's exactly; Skybox/Procedural computes its colours per vertex
// of the sky sphere, which the reference does not model.
bool referenceDrawsSkybox(scene::SkyboxShader shader);

}  // namespace prism::reference
