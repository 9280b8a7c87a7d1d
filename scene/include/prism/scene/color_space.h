#pragma once
// Colour space: the one type that scenes, compile options, manifests and
// validation share, its names, and the exact sRGB curve of docs/SHADERLIB.md
// ("Colour space").

#include <optional>
#include <string_view>

#include "prism/scene/math.h"

namespace prism::scene {

// Unity's Player setting: in gamma space shaders see colours as stored (and
// UNITY_COLORSPACE_GAMMA is defined); in linear space colour textures and
// colours are decoded to linear and the target encodes on write.
enum class ColorSpace { Gamma, Linear };

// "gamma" or "linear", as scenes, manifests, build stamps and reports spell it.
const char* colorSpaceName(ColorSpace space);
std::optional<ColorSpace> parseColorSpace(std::string_view name);

// The sRGB curve per channel, no clamping; negative values take the linear
// branch and stay negative.
double linearToSrgb(double linear);
double srgbToLinear(double encoded);
scene::Vec3 linearToSrgb(scene::Vec3 linear);
scene::Vec3 srgbToLinear(scene::Vec3 encoded);

}  // namespace prism::scene
