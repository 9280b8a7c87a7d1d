#include "prism/scene/procedural_sky.h"

#include "prism/scene/color_space.h"
#include "prism/scene/light_assignment.h"

namespace prism::scene {

scene::Vec3 skyRadiance(const scene::ProceduralSky& sky, scene::Vec3 direction, scene::Vec3 sunDirection,
                       scene::Vec3 sunColor) {
  // Ground below the horizon; above it, horizon to zenith by the sine of the
  // elevation squared-root, which keeps a bright band near the horizon.
  scene::Vec3 base;
  if (direction.y < 0) {
    const double t = std::min(1.0, -direction.y * 4);
    base = sky.horizon * (1 - t) + sky.ground * t;
  } else {
    const double t = std::sqrt(direction.y);
    base = sky.horizon * (1 - t) + sky.zenith * t;
  }
  // A sun disc with a soft edge and a faint glow around it.
  const double cosAngle = scene::dot(direction, sunDirection);
  const double angle = std::acos(std::clamp(cosAngle, -1.0, 1.0));
  double sun = 0;
  if (sky.sunSize > 0) {
    const double edge = std::clamp((sky.sunSize - angle) / (0.25 * sky.sunSize), 0.0, 1.0);
    sun = edge * sky.sunIntensity + 0.1 * std::pow(std::max(0.0, cosAngle), 64);
  }
  return (base + sunColor * sun) * sky.exposure;
}

void skySun(const scene::Scene& scene, scene::Vec3& direction, scene::Vec3& color) {
  direction = {0, 0, 1};
  color = {0, 0, 0};
  double best = -1;
  for (const scene::Light& light : scene.lights) {
    if (!light.enabled || light.type != scene::LightType::Directional) continue;
    const double brightness = scene::lightImportance(light, {});
    if (brightness <= best) continue;
    best = brightness;
    direction = -light.forward();
    color = scene::Vec3{srgbToLinear(light.color.x), srgbToLinear(light.color.y), srgbToLinear(light.color.z)} *
            light.intensity;
  }
}

}  // namespace prism::scene
