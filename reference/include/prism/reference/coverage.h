#pragma once
// What covers each pixel of a reference image, and the silhouette mask built
// from it: the pixels whose value depends on exactly where an edge falls, so
// that a GPU and the reference may legitimately disagree there.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace prism::reference {

struct Coverage {
  int width = 0, height = 0;
  // Per pixel, row 0 at the top; -1 where only the background is seen.
  std::vector<int32_t> object;    // index into Scene::objects
  std::vector<int32_t> surface;   // a smooth patch of the object's mesh: triangles joined by shared vertices
  std::vector<int32_t> triangle;  // index of the triangle in the object's mesh
  std::vector<double> depth;      // framebuffer depth of what is seen, 1 for the background
  // The nearest depth of any other surface drawn at the pixel (1 when none):
  // where it is within kDepthTieTolerance of `depth`, which of the two a GPU
  // shows depends on rounding and draw order (coplanar faces, z-fighting).
  std::vector<double> runnerUpDepth;

  size_t coveredPixels() const;
  bool depthTie(size_t pixel) const;
};

// About 2 mm at 7.5 m with the default near plane (0.3): far below any
// intended separation of surfaces, far above float depth rounding.
inline constexpr double kDepthTieTolerance = 1e-5;

// 1 for a pixel whose 3 × 3 neighbourhood sees more than one (object,
// surface) pair (the background counts as one) or holds a depth tie:
// silhouettes, intersections of objects, creases between flat faces (a cube's
// faces share no vertex) and coplanar surfaces.
std::vector<uint8_t> edgeMask(const Coverage& coverage);

}  // namespace prism::reference
