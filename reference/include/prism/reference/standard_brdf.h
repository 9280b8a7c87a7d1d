#pragma once
// The shader library's surface model in double precision, written from
// docs/SHADERLIB.md ("Metallic workflow", "The BRDF"): DiffuseAndSpecularFromMetallic
// and UNITY_BRDF_PBS (= BRDF1_Unity_PBS), with its gamma-space branches.

#include "prism/runtime/math.h"

namespace prism::reference {

struct MetallicSurface {
  math::Vec3 diffuse;   // albedo · oneMinusReflectivity
  math::Vec3 specular;  // specColor
  double oneMinusReflectivity = 1;
};

// `gammaSpace` picks unity_ColorSpaceDielectricSpec (0.04 linear, 0.220916301 gamma).
MetallicSurface diffuseAndSpecularFromMetallic(math::Vec3 albedo, double metallic, bool gammaSpace);

struct BrdfInputs {
  math::Vec3 diffuse, specular;  // diffColor, specColor
  double oneMinusReflectivity = 1;
  double smoothness = 0.5;
  math::Vec3 normal, view;       // unit
  math::Vec3 lightDirection;     // unit, towards the light
  math::Vec3 lightColor;         // C
  double lightNdotL = 0;         // light.ndotl as the shader passes it
  math::Vec3 indirectDiffuse;    // gi.diffuse
  math::Vec3 indirectSpecular;   // gi.specular
};

// The colour UNITY_BRDF_PBS returns (its alpha is 1).
math::Vec3 brdfPbs(const BrdfInputs& in, bool gammaSpace);

}  // namespace prism::reference
