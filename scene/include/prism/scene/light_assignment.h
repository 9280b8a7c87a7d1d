#pragma once
// Which lights light an object, and how: Unity's forward path, as Catlike Coding, "Rendering 5: Multiple Lights" describes it.
//
// Per object (docs/SCENE.md, "Forward lighting"):
//  - lights out of range of its bounds are skipped (directional lights always reach);
//  - the brightest directional light without a cookie is the main light of the
//    ForwardBase pass; it does not count against the pixel light count;
//  - important lights are always pixel lights, not-important ones never; the
//    remaining pixel slots (quality.pixelLightCount) go to auto lights by
//    importance = intensity x luminance(colour) x attenuation at the object;
//  - every other pixel light is one ForwardAdd draw;
//  - up to 4 of the remaining point lights become vertex lights; the rest,
//    with the ambient, go into the object's spherical harmonics;
//  - the last auto pixel light is also given to the vertex lights (or the SH),
//    and the last vertex light to the SH, with complementary weights, so a
//    light moving between modes does not pop.

#include <cstddef>
#include <optional>
#include <vector>

#include "prism/scene/scene.h"

namespace prism::scene {

// A light and the share of it this role carries (0..1).
struct WeightedLight {
  size_t light = 0;  // index into Scene::lights
  double weight = 1;
};

struct ObjectLighting {
  std::optional<WeightedLight> mainLight;  // in the ForwardBase pass
  std::vector<WeightedLight> additive;     // one ForwardAdd draw each, most important first
  std::vector<WeightedLight> vertex;       // at most 4 point lights: VERTEXLIGHT_ON
  std::vector<WeightedLight> sphericalHarmonics;
};

// Does the light's range reach the axis-aligned box (center, extents)?
bool lightReaches(const scene::Light& light, scene::Vec3 center, scene::Vec3 extents);

// intensity x luminance x attenuation at `point` (1 for directional lights).
double lightImportance(const scene::Light& light, scene::Vec3 point);

ObjectLighting assignLights(const scene::Scene& scene, scene::Vec3 center, scene::Vec3 extents);

// The variant keyword of a pixel light: DIRECTIONAL, DIRECTIONAL_COOKIE, POINT, POINT_COOKIE or SPOT.
const char* lightKeyword(const scene::Light& light);

}  // namespace prism::scene
