#include "prism/scene/color_space.h"

#include <cmath>

namespace prism::scene {

const char* colorSpaceName(ColorSpace space) { return space == ColorSpace::Linear ? "linear" : "gamma"; }

std::optional<ColorSpace> parseColorSpace(std::string_view name) {
  if (name == "gamma") return ColorSpace::Gamma;
  if (name == "linear") return ColorSpace::Linear;
  return std::nullopt;
}

double linearToSrgb(double x) { return x > 0.0031308 ? 1.055 * std::pow(x, 1 / 2.4) - 0.055 : 12.92 * x; }
double srgbToLinear(double x) { return x > 0.04045 ? std::pow((x + 0.055) / 1.055, 2.4) : x / 12.92; }
scene::Vec3 linearToSrgb(scene::Vec3 c) { return {linearToSrgb(c.x), linearToSrgb(c.y), linearToSrgb(c.z)}; }
scene::Vec3 srgbToLinear(scene::Vec3 c) { return {srgbToLinear(c.x), srgbToLinear(c.y), srgbToLinear(c.z)}; }

}  // namespace prism::scene
