#pragma once
// Triangle rasterization by the Vulkan rules, in double precision, for the
// CPU reference renderer:
//  - clip space in, Vulkan's: the triangle is clipped to 0 <= z <= w (no depth
//    clamp), so every vertex that reaches the screen has w > 0;
//  - viewport (0, 0, width, height), depth range 0..1: x_f = (x/w + 1)·width/2,
//    y_f = (y/w + 1)·height/2 (y grows downwards), depth = z/w;
//  - framebuffer positions snapped to `subpixelBits` fractional bits
//    (lavapipe has 8), as the device's fixed-point rasterizer does;
//  - a pixel is covered when its centre (x + ½, y + ½) is inside the triangle,
//    or on an edge that is a top or a left edge (the top-left rule), so two
//    triangles sharing an edge never both cover a pixel on it;
//  - facing from the sign of Vulkan's area formula
//    a = −½ Σ (x_i·y_{i+1} − x_{i+1}·y_i): with clockwise front faces (the
//    meshes of runtime/mesh.h) a triangle is front-facing when a < 0;
//  - depth is interpolated linearly in screen space, attributes
//    perspective-correctly: the weights a fragment carries are
//    (λ_i / w_i) / Σ_j (λ_j / w_j) over the triangle's three vertices.

#include <array>
#include <functional>

#include "prism/scene/math.h"

namespace prism::reference {

enum class CullMode { Off, Front, Back };

struct RasterState {
  CullMode cull = CullMode::Back;
  bool frontFaceClockwise = true;  // false for a mirroring object matrix (negative determinant)
  int subpixelBits = 8;            // 0: no snapping
  // Where a fragment's attributes are evaluated, relative to the pixel's
  // centre, in pixels; coverage and depth are always the centre's.
  std::array<double, 2> attributeOffset = {0, 0};
};

struct Fragment {
  int x = 0, y = 0;
  double depth = 0;                    // framebuffer depth, 0..1
  std::array<double, 3> weights{};     // perspective-correct, of the original three vertices; sum to 1
  bool frontFacing = true;
};

// Calls `emit` once for every pixel of the width × height target the triangle
// covers. `clip` are the three vertices in clip space, in the mesh's order.
void rasterizeTriangle(const std::array<scene::Vec4, 3>& clip, int width, int height, const RasterState& state,
                       const std::function<void(const Fragment&)>& emit);

}  // namespace prism::reference
