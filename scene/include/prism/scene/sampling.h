#pragma once
// Samplers that follow the Vulkan sampling rules exactly, in double precision,
// and the storage precision of texel values.

#include "prism/scene/cube_image.h"
#include "prism/scene/image.h"
#include "prism/scene/math.h"

namespace prism::scene {

// Storage precision of a texture's values: every value rounded as that
// format would store it (Float16: IEEE half, round to nearest even, no
// denormal flush; Unorm8: round(v·255)/255 of v clamped to [0, 1]). The
// renderer uploads the result as float, so sampling sees the stored values.
enum class TexelPrecision { Float32, Float16, Unorm8 };
Image withPrecision(Image image, TexelPrecision precision);

// Vulkan's cube face selection and coordinate transform (spec table "Cube Map
// Face and Coordinate Selection"): the major axis picks the face, ties going to
// z over y over x (the spec's recommended rule, which lavapipe follows):
//   +x: sc = −z, tc = −y   −x: sc = +z, tc = −y   +y: sc = +x, tc = +z
//   −y: sc = +x, tc = −z   +z: sc = +x, tc = −y   −z: sc = −x, tc = −y
//   s = ½(sc/|ma| + 1), t = ½(tc/|ma| + 1)
struct CubeFaceCoord {
  int face = 4;
  double s = 0.5, t = 0.5;
};
CubeFaceCoord cubeFaceCoord(scene::Vec3 direction);

// Bilinear sample of a cube map at `direction` (need not be unit), as a Vulkan
// sampler with linear min/mag filter and one mip level: cubeFaceCoord, then
// the 2×2 footprint of sampleBilinear on that face, with Vulkan's cube map edge
// handling (always on in Vulkan): a texel beyond one edge is read from the
// adjacent face; a texel beyond a corner is the average of the three texels
// meeting there (the spec's "should"; an implementation may differ there).
// Checked against lavapipe (llvmpipe, LLVM 15, R32G32B32A32_SFLOAT faces): it
// agrees to 3e-7 on random, edge and exact-corner directions. A zero or non-finite direction, or an invalid cube, gives
// (0, 0, 0, 0).
scene::Vec4 sampleCube(const CubeImage& cube, scene::Vec3 direction);

// Bilinear sample (linear min/mag filter, one mip level) at normalized (u, v),
// per the Vulkan rules: x = u·width − 0.5, i0 = floor(x), i1 = i0 + 1,
// α = x − i0 (same for v, j, β); each index wrapped by the address mode —
// repeat: i mod size; otherwise clamp-to-edge: clamp(i, 0, size − 1) — and
// result = (1−α)(1−β)·T[i0,j0] + α(1−β)·T[i1,j0] + (1−α)β·T[i0,j1] + αβ·T[i1,j1].
// Texel centres are at ((i + 0.5)/width, (j + 0.5)/height). No sub-texel
// quantization (Vulkan allows rounding α, β to subTexelPrecisionBits ≥ 4;
// lavapipe with float textures agreed with this to 3e-7). Non-finite
// coordinates or an invalid image give (0, 0, 0, 0).
scene::Vec4 sampleBilinear(const Image& image, double u, double v, bool repeat);

}  // namespace prism::scene
