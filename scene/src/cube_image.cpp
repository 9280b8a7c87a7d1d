#include "prism/scene/cube_image.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "prism/scene/png.h"

namespace prism::scene {
namespace {

const char* const kFaceNames[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

}  // namespace

bool isValidCube(const CubeImage& cube) {
  const int n = cube.faces[0].width;
  for (const Image& face : cube.faces)
    if (!isValidImage(face) || face.width != n || face.height != n) return false;
  return true;
}

std::optional<CubeImage> loadCubeFaces(const std::array<std::string, 6>& paths, DiagnosticList& diagnostics) {
  CubeImage cube;
  bool ok = true;
  for (int f = 0; f < 6; ++f) {
    std::optional<Image> image = loadPng(paths[static_cast<size_t>(f)], diagnostics);
    if (!image) {
      ok = false;
      continue;
    }
    cube.faces[static_cast<size_t>(f)] = std::move(*image);
  }
  if (!ok) return std::nullopt;
  const Image& first = cube.faces[0];
  for (int f = 0; f < 6; ++f) {
    const Image& face = cube.faces[static_cast<size_t>(f)];
    const std::string size = std::to_string(face.width) + "x" + std::to_string(face.height);
    if (face.width != face.height) {
      diagnostics.error({paths[static_cast<size_t>(f)], 0, 0},
                        std::string("cube face ") + kFaceNames[f] + " must be square, is " + size);
      ok = false;
    } else if (face.width != first.width) {
      diagnostics.error({paths[static_cast<size_t>(f)], 0, 0},
                        std::string("cube face ") + kFaceNames[f] + " is " + size + ", face +X is " +
                            std::to_string(first.width) + "x" + std::to_string(first.height));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return cube;
}

std::optional<CubeImage> cubeFromCross(const Image& cross, DiagnosticList& diagnostics, const std::string& sourceName) {
  const SourceLocation at{sourceName, 0, 0};
  if (!isValidImage(cross)) {
    diagnostics.error(at, "invalid image");
    return std::nullopt;
  }
  if (cross.width % 4 != 0 || cross.height % 3 != 0 || cross.width / 4 != cross.height / 3) {
    diagnostics.error(at, "a horizontal-cross cube map must be 4N x 3N pixels, is " + std::to_string(cross.width) +
                              "x" + std::to_string(cross.height));
    return std::nullopt;
  }
  const int n = cross.width / 4;
  // Cell (column, row) of each layer in the cross.
  static const int kCell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  CubeImage cube;
  for (int f = 0; f < 6; ++f) {
    Image face = blankImage(n, n);
    const int x0 = kCell[f][0] * n, y0 = kCell[f][1] * n;
    for (int y = 0; y < n; ++y)
      std::memcpy(face.texel(0, y), cross.texel(x0, y0 + y), static_cast<size_t>(n) * 4 * sizeof(float));
    cube.faces[static_cast<size_t>(f)] = std::move(face);
  }
  return cube;
}

std::optional<CubeImage> loadCubeCross(const std::string& path, DiagnosticList& diagnostics) {
  std::optional<Image> image = loadPng(path, diagnostics);
  if (!image) return std::nullopt;
  return cubeFromCross(*image, diagnostics, path);
}

}  // namespace prism::scene
