#pragma once
// The golden image rule of the render tests (docs/TESTING.md), in one place
// for every test that compares a render with its golden PNG: a pixel matches
// when each channel is within 3/255 of the golden, or of a golden pixel at
// most one pixel away; at most 0.1% of the pixels may fail.

#include <string>

#include "prism/scene/image.h"

namespace prism::test {

struct GoldenMatch {
  bool matches = false;
  std::string summary;  // sizes, or the mismatch count and error statistics
};

GoldenMatch matchGoldenImage(const scene::Image& actual, const scene::Image& golden);

}  // namespace prism::test
