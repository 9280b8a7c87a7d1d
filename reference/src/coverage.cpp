#include "prism/reference/coverage.h"

namespace prism::reference {

size_t Coverage::coveredPixels() const {
  size_t n = 0;
  for (int32_t o : object) n += o >= 0 ? 1 : 0;
  return n;
}

bool Coverage::depthTie(size_t pixel) const {
  return object[pixel] >= 0 && runnerUpDepth[pixel] - depth[pixel] <= kDepthTieTolerance;
}

std::vector<uint8_t> edgeMask(const Coverage& c) {
  std::vector<uint8_t> mask(static_cast<size_t>(c.width) * c.height, 0);
  auto index = [&](int x, int y) { return static_cast<size_t>(y) * c.width + x; };
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const size_t i = index(x, y);
      for (int dy = -1; dy <= 1 && !mask[i]; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= c.width || ny >= c.height) continue;
          const size_t j = index(nx, ny);
          if (c.object[j] != c.object[i] || c.surface[j] != c.surface[i] || c.depthTie(j)) {
            mask[i] = 1;
            break;
          }
        }
    }
  return mask;
}

}  // namespace prism::reference
