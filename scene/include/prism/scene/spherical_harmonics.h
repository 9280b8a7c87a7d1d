#pragma once
// L2 spherical harmonics for the lights that are neither pixel nor vertex
// lights, and for the ambient colour or sky, packed the way ShadeSH9 reads
// them (unity_SHAr ... unity_SHC, docs/SHADERLIB.md).
//
// The SH holds linear values and approximates what the BRDF's gi.diffuse
// wants: for a light of colour c from direction d, c * max(0, n.d); for a
// uniform ambient colour a, a; for an environment of radiance R(w),
// irradiance / pi.

#include <array>
#include <functional>

#include "prism/scene/math.h"

namespace prism::scene {

// Coefficients (RGB) of the real basis in this order: Y00; Y1-1 (y), Y10 (z),
// Y11 (x); Y2-2 (xy), Y2-1 (yz), Y20 (3z^2-1), Y21 (xz), Y22 (x^2-y^2).
using Sh9 = std::array<scene::Vec3, 9>;

std::array<double, 9> shBasis(scene::Vec3 n);

// Adds a light of colour c (already scaled by intensity and attenuation)
// arriving from direction `towardLight`, convolved with the clamped cosine.
void addDirectionalLight(Sh9& sh, scene::Vec3 towardLight, scene::Vec3 color);

// Adds a uniform colour: evaluate() returns it in every direction.
void addAmbient(Sh9& sh, scene::Vec3 color);

// Adds an environment by numerical integration over `samples` directions
// (a Fibonacci sphere, deterministic).
void addEnvironment(Sh9& sh, const std::function<scene::Vec3(scene::Vec3)>& radiance, int samples = 4096);

// The SH at normal n, as ShadeSH9 computes it before any gamma conversion.
scene::Vec3 evaluate(const Sh9& sh, scene::Vec3 n);

struct PackedSh {
  scene::Vec4 shAr, shAg, shAb;  // linear + constant terms, per channel: (x, y, z, constant)
  scene::Vec4 shBr, shBg, shBb;  // quadratic: (xy, yz, zz, xz)
  scene::Vec4 shC;               // x^2 - y^2, rgb
};

PackedSh packSh(const Sh9& sh);

}  // namespace prism::scene
