#pragma once
// The uniforms and textures Unity's forward path gives a draw for its lights
// (Catlike Coding, "Rendering 5: Multiple Lights"; docs/SCENE.md): the pixel
// light's position, colour, unity_WorldToLight and light textures; the four
// vertex lights; the L2 spherical harmonics of ambient and SH lights.

#include <vector>

#include "prism/runtime/frame_plan.h"
#include "prism/scene/light_assignment.h"
#include "prism/scene/spherical_harmonics.h"

namespace prism::runtime {

// `weighted` null: no pixel light (black, pointing down the z axis).
void setLightUniforms(const scene::Scene& scene, const scene::WeightedLight* weighted, PlannedDraw& draw);
void setVertexLights(const scene::Scene& scene, const std::vector<scene::WeightedLight>& vertex, PlannedDraw& draw);
// Ambient (colour or procedural sky) and the object's SH lights, projected at `center`.
scene::Sh9 objectSh(const scene::Scene& scene, const scene::ObjectLighting& lighting, scene::Vec3 center);
void setSh(const scene::Sh9& sh, PlannedDraw& draw);

}  // namespace prism::runtime
