#pragma once
// CPU-side images shared by the Vulkan renderer and the CPU reference
// (PNG files: png.h; Unity's built-in textures: unity_textures.h; cube maps:
// cube_image.h; samplers: sampling.h).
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

#include <vector>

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

// width×height texels of (0, 0, 0, 0).
Image blankImage(int width, int height);

Image solidImage(int width, int height, double r, double g, double b, double a);

// Rows in reverse order (row 0 becomes the last).
Image flipRows(const Image& image);

}  // namespace prism::scene
