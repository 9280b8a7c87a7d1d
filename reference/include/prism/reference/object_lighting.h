#pragma once
// Which lights light an object in which pass, for the reference: the roles of
// runtime/light_assignment.h (scene model) turned into the standard model's
// inputs — pixel lights with their colour as `_LightColor0` holds it, vertex
// lights as Shade4PointLights takes them, and the SH of the ambient and the
// remaining lights (docs/SCENE.md, "Forward lighting").

#include <optional>
#include <vector>

#include "prism/reference/reference_renderer.h"
#include "prism/reference/sh_lighting.h"
#include "prism/reference/vertex_lights.h"
#include "prism/scene/scene.h"

namespace prism::reference {

struct PixelLightRole {
  size_t light = 0;  // index into Scene::lights
  double weight = 1;
};

struct ObjectLightingPlan {
  std::optional<PixelLightRole> main;     // ForwardBase's directional light
  std::vector<PixelLightRole> additive;   // one ForwardAdd pass each
  std::vector<VertexLight> vertex;        // VERTEXLIGHT_ON when not empty
  ShLighting sh;                          // ambient + SH lights
};

// `center`, `extents`: the object's world bounds.
ObjectLightingPlan planObjectLighting(const scene::Scene& scene, scene::Vec3 center, scene::Vec3 extents,
                                      const LightingApproximations& approximations);

// colour × intensity × weight in the scene's colour space, as the light uniforms hold it.
scene::Vec3 shaderLightColor(const scene::Scene& scene, const scene::Light& light, double weight);

}  // namespace prism::reference
