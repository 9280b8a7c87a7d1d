#pragma once
// Shade4PointLights of docs/SHADERLIB.md ("Vertex lights"), in double: the
// diffuse of up to four point lights, evaluated per vertex by the standard
// model and interpolated to the pixel.

#include <vector>

#include "prism/scene/math.h"

namespace prism::reference {

struct VertexLight {
  scene::Vec3 position;
  scene::Vec3 color;          // as unity_LightColor holds it: scene colour space, × intensity × weight
  double attenuation = 0;    // unity_4LightAtten0 = 25 / range²
};

// Σ_k color_k · max(0, n·Δ_k / |Δ_k|) / (1 + |Δ_k|²·atten_k), |Δ_k|² clamped to ≥ 1e-6.
scene::Vec3 shadeFourPointLights(const std::vector<VertexLight>& lights, scene::Vec3 position, scene::Vec3 normal);

}  // namespace prism::reference
