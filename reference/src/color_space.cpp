#include "prism/reference/color_space.h"

#include <cmath>

namespace prism::reference {

double linearToSrgb(double x) { return x > 0.0031308 ? 1.055 * std::pow(x, 1 / 2.4) - 0.055 : 12.92 * x; }
double srgbToLinear(double x) { return x > 0.04045 ? std::pow((x + 0.055) / 1.055, 2.4) : x / 12.92; }
math::Vec3 linearToSrgb(math::Vec3 c) { return {linearToSrgb(c.x), linearToSrgb(c.y), linearToSrgb(c.z)}; }
math::Vec3 srgbToLinear(math::Vec3 c) { return {srgbToLinear(c.x), srgbToLinear(c.y), srgbToLinear(c.z)}; }

}  // namespace prism::reference
