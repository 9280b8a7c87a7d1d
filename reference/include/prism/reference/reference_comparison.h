#pragma once
// A GPU frame (read back from an RGBA32F target) against the reference:
// error statistics over the pixels off the silhouettes, a per-pixel error
// map, and the images to show both.
//
// Two scales (docs/VALIDATION.md):
//  - linear: the difference in linear light (gamma scenes decode both values
//    with the exact sRGB curve first), unclamped;
//  - output steps: the difference of what an 8-bit display target would get,
//    in units of 1/255 but not rounded: values clamped to [0, 1] and, in a
//    linear scene, sRGB-encoded as the sRGB target does. Thresholds are here.

#include <cstdint>
#include <vector>

#include "prism/reference/reference_renderer.h"
#include "prism/scene/image.h"

namespace prism::reference {

struct ComparisonOptions {
  double thresholdSteps = 2;  // a pixel fails above this many output steps
  bool maskEdges = true;      // leave out edgeMask() pixels
  // Per pixel, steps added to its threshold (texel_precision.h); null: none.
  const std::vector<float>* allowance = nullptr;
};

struct ComparisonMetrics {
  bool sameSize = false;
  size_t pixels = 0;         // all of the image
  size_t compared = 0;       // not masked
  size_t covered = 0;        // compared pixels that see an object
  size_t overThreshold = 0;  // compared pixels with a channel above the threshold (plus the pixel's allowance)
  size_t withinAllowance = 0;  // compared pixels above the threshold but within their allowance
  size_t nonFinite = 0;      // GPU pixels with NaN or Inf in RGB, masked or not
  double maxLinear = 0, meanLinear = 0;  // per RGB channel, over compared pixels
  double maxSteps = 0, meanSteps = 0;
  double psnr = 0;           // dB over output values in [0, 1]; infinity when equal
  int worstX = -1, worstY = -1;  // where maxSteps is
  // The over-threshold pixel furthest past its allowed error, and its error (-1, -1 and 0 when none).
  int worstOverX = -1, worstOverY = -1;
  double worstOverSteps = 0;

  double shareOverThreshold() const { return compared ? double(overThreshold) / compared : 0; }
};

struct ReferenceComparison {
  ComparisonMetrics metrics;
  int width = 0, height = 0;
  std::vector<float> errorSteps;  // per pixel, the largest RGB channel's; NaN where the GPU value is not finite
  std::vector<uint8_t> masked;    // 1: left out of the statistics
};

// `gpu` holds target values (RenderOptions::floatTarget).
ReferenceComparison compareWithReference(const scene::Image& gpu, const ReferenceImage& reference,
                                         const ComparisonOptions& options);

// The reference as the RGBA32F image a GPU returns (alpha 1), e.g. to compare
// one reference with another: same model against ground truth.
scene::Image asTargetImage(const ReferenceImage& reference);

// What an 8-bit target would show, for PNGs: clamped, sRGB-encoded in linear scenes.
double outputValue(double targetValue, scene::ColorSpace colorSpace);
scene::Image displayImage(const scene::Image& target, scene::ColorSpace colorSpace);
scene::Image displayImage(const ReferenceImage& reference);

}  // namespace prism::reference
