#include "prism/reference/texel_precision.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "prism/reference/reference_comparison.h"

namespace prism::reference {

std::vector<float> texelPrecisionAllowance(const LoadedReferenceScene& scene, const ReferenceOptions& options,
                                           const ReferenceImage& reference, int subTexelBits) {
  // The four ways a GPU's sample may move: along u and v by a sub-texel step,
  // across x and y by a sub-pixel step.
  const double texelStep = std::ldexp(1.0, -std::max(subTexelBits, 0));
  const double pixelStep = options.subpixelBits > 0 ? std::ldexp(1.0, -options.subpixelBits) : 0;
  const size_t pixels = reference.color.size();
  std::vector<float> allowance(pixels, 0);
  for (int axis = 0; axis < 4; ++axis) {
    std::vector<float> alongAxis(pixels, 0);
    for (double sign : {1.0, -1.0}) {
      ReferenceOptions moved = options;
      if (axis < 2)
        moved.texelShift[axis] += sign * texelStep;
      else
        moved.attributeOffset[axis - 2] += sign * pixelStep;
      // The moved reference as a GPU frame against the reference: its error per pixel.
      const ReferenceComparison change = compareWithReference(asTargetImage(scene.render(moved)), reference, {0, false});
      for (size_t i = 0; i < pixels; ++i) alongAxis[i] = std::max(alongAxis[i], change.errorSteps[i]);
    }
    for (size_t i = 0; i < pixels; ++i) allowance[i] += alongAxis[i];
  }
  return allowance;
}

}  // namespace prism::reference
