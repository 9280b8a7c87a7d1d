#pragma once
// The exact sRGB curve of docs/SHADERLIB.md ("Colour space"), per channel, no
// clamping; negative values take the linear branch and stay negative.

#include "prism/runtime/math.h"

namespace prism::reference {

double linearToSrgb(double linear);
double srgbToLinear(double encoded);
math::Vec3 linearToSrgb(math::Vec3 linear);
math::Vec3 srgbToLinear(math::Vec3 encoded);

}  // namespace prism::reference
