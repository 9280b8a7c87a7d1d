#include "golden_image.h"

#include "prism/scene/image_compare.h"

namespace prism::test {

GoldenMatch matchGoldenImage(const scene::Image& actual, const scene::Image& golden) {
  const scene::ImageComparison c = compareImages(actual, golden, 3.0 / 255, 1);
  if (!c.sameSize) return {false, "the image and its golden differ in size"};
  return {c.mismatched <= c.pixels / 1000,
          std::to_string(c.mismatched) + " of " + std::to_string(c.pixels) + " pixels differ; max error " +
              std::to_string(c.maxError * 255) + "/255, mean " + std::to_string(c.meanError * 255) + "/255, PSNR " +
              std::to_string(c.psnr) + " dB"};
}

}  // namespace prism::test
