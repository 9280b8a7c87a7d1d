#include "prism/reference/sky.h"

#include <algorithm>
#include <cmath>

#include "prism/scene/color_space.h"

namespace prism::reference {

SkySun skySunOf(const scene::Scene& scene) {
  SkySun sun;
  double brightest = -1;
  for (const scene::Light& light : scene.lights) {
    if (!light.enabled || light.type != scene::LightType::Directional) continue;
    const double b = light.intensity * (0.2126 * light.color.x + 0.7152 * light.color.y + 0.0722 * light.color.z);
    if (b <= brightest) continue;
    brightest = b;
    sun.direction = -light.forward();
    sun.color = srgbToLinear(light.color) * light.intensity;
  }
  return sun;
}

scene::Vec3 skyRadianceAlong(const scene::ProceduralSky& sky, scene::Vec3 d, const SkySun& sun) {
  scene::Vec3 base;
  if (d.y < 0) {
    const double t = std::min(1.0, -4 * d.y);
    base = sky.horizon + (sky.ground - sky.horizon) * t;
  } else {
    const double t = std::sqrt(d.y);
    base = sky.horizon + (sky.zenith - sky.horizon) * t;
  }
  double disc = 0;
  if (sky.sunSize > 0) {
    const double cosine = scene::dot(d, sun.direction);
    const double angle = std::acos(std::clamp(cosine, -1.0, 1.0));
    const double edge = std::clamp((sky.sunSize - angle) / (0.25 * sky.sunSize), 0.0, 1.0);
    disc = edge * sky.sunIntensity + 0.1 * std::pow(std::max(0.0, cosine), 64);
  }
  return (base + sun.color * disc) * sky.exposure;
}

}  // namespace prism::reference
