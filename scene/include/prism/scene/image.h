#pragma once
// CPU-side images shared by the Vulkan renderer and the CPU reference: PNG
// input/output, ShaderLab's default textures, the light textures the runtime
// owns (falloff table, default spot cookie), cube maps, and samplers that
// follow the Vulkan sampling rules exactly, in double precision.
//
// Storage: 4 float channels per texel (RGBA), row-major, row 0 first
// ("memory order"). Values are stored as they are, never colour-converted:
// an 8-bit PNG texel k reads as k/255 (16-bit: k/65535), whatever colour space
// the texture is meant in. Upload float formats (R32G32B32A32_SFLOAT, or
// R32_SFLOAT for the falloff table's R) to give the GPU exactly these values.
// For a colour texture in a linear-space scene the GPU view is *_SRGB
// (decode per texel, before filtering): a reference then decodes every texel
// with the exact sRGB curve (docs/SHADERLIB.md) before calling the samplers.
//
// Rows and UVs:
//   - loadPng gives the picture's top row as row 0; writePng writes row 0 as
//     the top row.
//   - sampleBilinear uses Vulkan's texture coordinates: v = 0 is the start of
//     row 0.
//   - Unity's uv (0, 0) is the BOTTOM-left of a picture. To show a PNG on a
//     mesh as Unity would, upload flipRows(loadPng(...)) (bottom row first) and
//     let the reference sample that same flipped Image. Every image generated
//     here is symmetric under that flip, so no flip is needed for them.
//   - Cube faces are NOT flipped: each face is uploaded row 0 first, exactly as
//     it appears in a horizontal cross, which is what the cube-map rules expect.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "prism/diagnostics/diagnostic.h"
#include "prism/scene/math.h"

namespace prism::scene {

struct Image {
  int width = 0, height = 0;
  int channels = 4;           // always 4 (RGBA)
  std::vector<float> pixels;  // width·height·4 values, linear values as stored, rows top to bottom (row 0 first)

  float* texel(int x, int y) { return &pixels[(static_cast<size_t>(y) * width + x) * 4]; }
  const float* texel(int x, int y) const { return &pixels[(static_cast<size_t>(y) * width + x) * 4]; }
  scene::Vec4 at(int x, int y) const {
    const float* p = texel(x, y);
    return {p[0], p[1], p[2], p[3]};
  }
};

// True when width, height > 0, channels == 4 and pixels holds width·height·4 values.
bool isValidImage(const Image& image);

// A PNG file of any bit depth and colour type: grey g → (g, g, g, 1), grey +
// alpha → (g, g, g, a), RGB → (r, g, b, 1); 8-bit values k → k/255, 16-bit
// → k/65535. Gamma/colour chunks are ignored (values as stored). Diagnostics:
// "cannot open file", "not a PNG file", "cannot decode PNG: <reason>".
std::optional<Image> loadPng(const std::string& path, DiagnosticList& diagnostics);

// 8-bit RGBA PNG: each value clamped to [0, 1] (NaN → 0) and rounded,
// round(v·255). Written to a temporary file beside `path`, then renamed.
// So loadPng(writePng(img)) == img whenever img holds only values k/255.
bool writePng(const Image& image, const std::string& path, DiagnosticList& diagnostics);

Image solidImage(int width, int height, double r, double g, double b, double a);

// Rows in reverse order (row 0 becomes the last).
Image flipRows(const Image& image);

// ShaderLab's texture property defaults, as 4×4 solid images of Unity's 8-bit
// values (k/255, in the texture's own space like any colour texture):
//   "white" (1, 1, 1, 1)        "black" (0, 0, 0, 0)      "red" (1, 0, 0, 0)
//   "gray"  (128/255 ×4)         = 0.50196078…  (Unity's 0.5 stored in 8 bits)
//   "bump"  (128/255, 128/255, 1, 128/255)
//   ""      = "gray" (Unity uses gray for an empty name)
// Any other name: std::nullopt (Unity also falls back to gray; the caller
// decides whether to warn).
std::optional<Image> defaultTexture(const std::string& name);

// The point/spot falloff f(t) of docs/SHADERLIB.md, exactly, in double:
// 1/(1+25t) for t ≤ 0.64, 1/(1+25t)·(1−t)/0.36 for 0.64 < t < 1, 0 for t ≥ 1
// (and 1/(1+25·0) = 1 for t ≤ 0).
double falloff(double t);

// The falloff table, size×1 (docs/SHADERLIB.md recommends 1024): texel i holds
// (T[i], 0, 0, 1) with T[i] = float(f((i + 0.5)/size)) for i < size − 1 and
// T[size − 1] = 0 exactly. (T, 0, 0, 1) is also what the GPU returns for an
// R32_SFLOAT texture of T. Sample with linear filter, clamp-to-edge, 1 mip.
Image falloffTable(int size = 1024);

// Storage precision of a texture's values: every value rounded as that
// format would store it (Float16: IEEE half, round to nearest even, no
// denormal flush; Unorm8: round(v·255)/255 of v clamped to [0, 1]). The
// renderer uploads the result as float, so sampling sees the stored values.
enum class TexelPrecision { Float32, Float16, Unorm8 };
Image withPrecision(Image image, TexelPrecision precision);

// The default spot cookie, size×size, a soft disc in alpha (RGB = alpha, the
// shader reads .a). Texel (i, j) holds g(r) for r = the distance of its centre
// ((i + 0.5)/size, (j + 0.5)/size) from (0.5, 0.5) in uv:
//   r0 = 0.5 − √2/size, r1 = r0/2, S(x) = x²(3 − 2x)
//   g(r) = 1                        r ≤ r1
//        = 1 − S((r − r1)/(r0 − r1)) r1 < r < r0    (C¹, falling smoothly)
//        = 0                        r ≥ r0           (all 0 when r0 ≤ 0)
// The √2/size margin (one texel diagonal) makes the *filtered* value exactly 0
// at and beyond uv radius 0.5 (the cone's edge), not only the texels; the
// centre samples exactly 1 (size ≥ 8). Sample with linear filter and
// clamp-to-edge (all edge texels are 0, so anything outside [0,1]² is 0).
double defaultSpotCookieAlpha(double radius, int size);
Image defaultSpotCookie(int size = 128);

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
