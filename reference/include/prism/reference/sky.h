#pragma once
// The procedural sky of docs/SCENE.md ("The procedural sky"): its radiance,
// drawn per pixel behind the scene and projected into every object's SH.

#include "prism/scene/math.h"
#include "prism/scene/scene.h"

namespace prism::reference {

struct SkySun {
  scene::Vec3 direction{0, 0, 1};  // towards the sun
  scene::Vec3 color;               // linear, × intensity
};

// The brightest enabled directional light (intensity × luminance, the first of equals).
SkySun skySunOf(const scene::Scene& scene);

// Linear radiance along unit `direction`, before exposure and ambient intensity.
scene::Vec3 skyRadianceAlong(const scene::ProceduralSky& sky, scene::Vec3 direction, const SkySun& sun);

}  // namespace prism::reference
