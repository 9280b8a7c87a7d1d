#pragma once
// Fuzzy image comparison in the spirit of the Vulkan CTS: a pixel matches when
// every channel is within `tolerance` of the reference, or when some pixel of
// the reference within `searchRadius` is (rasterization may move an edge by a
// pixel between drivers). Reports the error statistics too.

#include <cstddef>

#include "prism/scene/image.h"

namespace prism::scene {

struct ImageComparison {
  bool sameSize = false;
  double maxError = 0;   // largest per-channel difference, RGB
  double meanError = 0;  // mean per-channel difference, RGB
  double psnr = 0;       // dB over RGB, infinity when identical
  size_t pixels = 0;
  size_t mismatched = 0;  // pixels failing even with the search radius
};

ImageComparison compareImages(const Image& actual, const Image& expected, double tolerance, int searchRadius);

}  // namespace prism::scene
