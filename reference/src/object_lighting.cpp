#include "prism/reference/object_lighting.h"

#include "prism/scene/color_space.h"
#include "prism/reference/falloff.h"
#include "prism/reference/sky.h"
#include "prism/scene/light_assignment.h"
#include "prism/scene/unity_textures.h"

namespace prism::reference {

scene::Vec3 shaderLightColor(const scene::Scene& scene, const scene::Light& light, double weight) {
  const scene::Vec3 c = scene.colorSpace == scene::ColorSpace::Linear ? srgbToLinear(light.color) : light.color;
  return c * (light.intensity * weight);
}

ObjectLightingPlan planObjectLighting(const scene::Scene& scene, scene::Vec3 center, scene::Vec3 extents,
                                      const LightingApproximations& approximations) {
  ObjectLightingPlan plan;
  if (scene.ambient.sky) {
    const SkySun sun = skySunOf(scene);
    const scene::ProceduralSky& sky = *scene.ambient.sky;
    const double intensity = scene.ambient.intensity;
    plan.sh.addEnvironment([&](scene::Vec3 d) { return skyRadianceAlong(sky, d, sun) * intensity; },
                           approximations.skySamples);
  } else {
    plan.sh.addUniform(srgbToLinear(scene.ambient.color) * scene.ambient.intensity);
  }

  if (!approximations.assignLights) {
    for (size_t i = 0; i < scene.lights.size(); ++i)
      if (scene.lights[i].enabled && scene.lights[i].intensity > 0) plan.additive.push_back({i, 1});
    return plan;
  }

  const scene::ObjectLighting roles = scene::assignLights(scene, center, extents);
  if (roles.mainLight) plan.main = PixelLightRole{roles.mainLight->light, roles.mainLight->weight};
  for (const scene::WeightedLight& w : roles.additive) plan.additive.push_back({w.light, w.weight});
  for (const scene::WeightedLight& w : roles.vertex) {
    const scene::Light& light = scene.lights[w.light];
    plan.vertex.push_back({light.position, shaderLightColor(scene, light, w.weight), 25 / (light.range * light.range)});
  }
  // An SH light arrives from the bounds centre's view of it, attenuated there, without cookie or cone.
  for (const scene::WeightedLight& w : roles.sphericalHarmonics) {
    const scene::Light& light = scene.lights[w.light];
    scene::Vec3 toward = -light.forward();
    double attenuation = 1;
    if (light.type != scene::LightType::Directional) {
      const scene::Vec3 d = light.position - center;
      toward = d;
      attenuation = exactFalloff(scene::dot(d, d) / (light.range * light.range));
    }
    plan.sh.addLight(toward, srgbToLinear(light.color) * (light.intensity * attenuation * w.weight));
  }
  return plan;
}

}  // namespace prism::reference
