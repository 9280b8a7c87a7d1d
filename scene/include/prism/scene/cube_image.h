#pragma once
// Cube maps: six faces, from six PNG files or a horizontal cross.

#include <array>
#include <optional>
#include <string>

#include "prism/diagnostics/diagnostic.h"
#include "prism/scene/image.h"

namespace prism::scene {

// Cube map faces in Vulkan layer order: 0 +X, 1 −X, 2 +Y, 3 −Y, 4 +Z, 5 −Z.
// All faces square and of one size.
struct CubeImage {
  std::array<Image, 6> faces;
};

// Six PNG files, in the layer order above; each must be square, all the same size.
std::optional<CubeImage> loadCubeFaces(const std::array<std::string, 6>& paths, DiagnosticList& diagnostics);

// A horizontal cross, width:height = 4:3, faces of N = width/4 = height/3:
//         [+Y]
//   [−X]  [+Z]  [+X]  [−Z]
//         [−Y]
// each face copied as seen (row 0 = its top). `sourceName` names the image in
// diagnostics.
std::optional<CubeImage> cubeFromCross(const Image& cross, DiagnosticList& diagnostics,
                                       const std::string& sourceName = "");
// loadPng + cubeFromCross.
std::optional<CubeImage> loadCubeCross(const std::string& path, DiagnosticList& diagnostics);

// True when all six faces are valid, square and of one size.
bool isValidCube(const CubeImage& cube);

}  // namespace prism::scene
