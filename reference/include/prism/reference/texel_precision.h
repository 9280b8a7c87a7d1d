#pragma once
// How far a GPU may legitimately be from the reference at each pixel because
// of where exactly it samples textures. Vulkan lets an implementation round a
// bilinear sample's weights to subTexelPrecisionBits (at least 4; 8 on
// lavapipe and on NVIDIA's driver), which moves the sample by up to 2^-bits
// of a texel along each axis, and snaps vertices to subPixelPrecisionBits
// (8 on both), where a float and a double position may round apart and move
// the triangle's interpolated coordinates by up to 2^-bits of a pixel. At a
// hard texel edge (a one-texel grid, a checker, a cutout's border) each is up
// to the edge's contrast / 2^bits; in a smooth texture next to nothing.
//
// The allowance at a pixel is what such moves change the reference by there,
// in output steps (1/255): for each of u and v (every material texture
// sample moved by ±2^-subTexelBits texel) and x and y (attributes evaluated
// ±2^-subpixelBits pixel from the centre), the larger change of the two
// signs, summed over the four. It goes through whatever the model does with
// the texel (lighting, cutout, blending, fog), so it holds for every family.

#include <vector>

#include "prism/reference/reference_renderer.h"

namespace prism::reference {

// Per pixel of `reference` (drawn from `scene` with the same options;
// options.subpixelBits is the device's), its allowance.
std::vector<float> texelPrecisionAllowance(const LoadedReferenceScene& scene, const ReferenceOptions& options,
                                           const ReferenceImage& reference, int subTexelBits);

}  // namespace prism::reference
