#pragma once
// The exact sRGB curve of docs/SHADERLIB.md ("Colour space"), per channel, no
// clamping; negative values take the linear branch and stay negative.

#include "prism/scene/math.h"

namespace prism::scene {

double linearToSrgb(double linear);
double srgbToLinear(double encoded);
scene::Vec3 linearToSrgb(scene::Vec3 linear);
scene::Vec3 srgbToLinear(scene::Vec3 encoded);

}  // namespace prism::scene
