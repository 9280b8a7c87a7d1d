#pragma once
// One scene light as the standard model's attenuation sees it
// (docs/SHADERLIB.md, "Light attenuation" and "unity_WorldToLight"):
// direction towards the light and attenuation at a world position, with its
// cookie sampled by the Vulkan sampler rules (runtime/image.h).

#include <optional>

#include "prism/diagnostics/diagnostic.h"
#include "prism/reference/falloff.h"
#include "prism/scene/image.h"
#include "prism/scene/math.h"
#include "prism/scene/scene.h"
#include "prism/scene/unity_textures.h"
#include "prism/scene/cube_image.h"

namespace prism::reference {

struct LightAtPoint {
  scene::Vec3 direction;  // unit, from the point towards the light
  double attenuation = 1;
};

class LightSource {
 public:
  // Loads the cookie (a 2D image shown as Unity shows it, or a cube map); a
  // spot light without one gets the runtime's default soft disc. Null with a
  // diagnostic when a cookie cannot be read.
  static std::optional<LightSource> create(const scene::Light& light, DiagnosticList& diagnostics);

  const scene::Light& light() const { return light_; }
  // World → light space as docs/SHADERLIB.md recommends it (range, cone and cookie size folded in).
  const scene::Mat4& worldToLight() const { return worldToLight_; }
  LightAtPoint at(scene::Vec3 worldPosition, const Falloff& falloff) const;

 private:
  scene::Light light_;
  scene::Mat4 worldToLight_;
  std::optional<scene::Image> cookie2D_;
  std::optional<scene::CubeImage> cookieCube_;
};

}  // namespace prism::reference
