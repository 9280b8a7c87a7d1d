#pragma once
// The procedural sky (docs/SCENE.md): drawn as the background and projected
// into every object's SH as its ambient light.

#include "prism/scene/math.h"
#include "prism/scene/scene.h"

namespace prism::scene {

// Linear radiance seen looking along `direction` (unit). `sunDirection` points
// towards the sun; `sunColor` is the main light's linear colour x intensity.
scene::Vec3 skyRadiance(const scene::ProceduralSky& sky, scene::Vec3 direction, scene::Vec3 sunDirection,
                       scene::Vec3 sunColor);

// Where the sun is: towards the brightest enabled directional light, else on
// the horizon (as Unity's default sky without a sun light). Also its colour.
void skySun(const scene::Scene& scene, scene::Vec3& direction, scene::Vec3& color);

}  // namespace prism::scene
