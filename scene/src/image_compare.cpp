#include "prism/scene/image_compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace prism::scene {
namespace {

double channelError(const Image& a, int ax, int ay, const Image& b, int bx, int by) {
  const float* p = a.texel(ax, ay);
  const float* q = b.texel(bx, by);
  return std::max({std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])});
}

}  // namespace

ImageComparison compareImages(const Image& actual, const Image& expected, double tolerance, int searchRadius) {
  ImageComparison c;
  c.sameSize = actual.width == expected.width && actual.height == expected.height;
  if (!c.sameSize) return c;
  c.pixels = static_cast<size_t>(actual.width) * actual.height;
  double sum = 0, squared = 0;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const double e = channelError(actual, x, y, expected, x, y);
      c.maxError = std::max(c.maxError, e);
      const float* p = actual.texel(x, y);
      const float* q = expected.texel(x, y);
      for (int ch = 0; ch < 3; ++ch) {
        sum += std::abs(p[ch] - q[ch]);
        squared += (p[ch] - q[ch]) * (p[ch] - q[ch]);
      }
      if (e <= tolerance) continue;
      bool near = false;
      for (int dy = -searchRadius; dy <= searchRadius && !near; ++dy)
        for (int dx = -searchRadius; dx <= searchRadius && !near; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= actual.width || ny >= actual.height) continue;
          near = channelError(actual, x, y, expected, nx, ny) <= tolerance;
        }
      if (!near) ++c.mismatched;
    }
  }
  c.meanError = sum / (3.0 * c.pixels);
  const double mse = squared / (3.0 * c.pixels);
  c.psnr = mse > 0 ? 10 * std::log10(1 / mse) : std::numeric_limits<double>::infinity();
  return c;
}

}  // namespace prism::scene
