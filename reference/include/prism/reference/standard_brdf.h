#pragma once
// The shader library's surface model in double precision, written from
// docs/SHADERLIB.md ("Metallic workflow", "The BRDF"): DiffuseAndSpecularFromMetallic
// and UNITY_BRDF_PBS (= BRDF1_Unity_PBS), with its gamma-space branches.

#include "prism/scene/math.h"

namespace prism::reference {

struct MetallicSurface {
  scene::Vec3 diffuse;   // albedo · oneMinusReflectivity
  scene::Vec3 specular;  // specColor
  double oneMinusReflectivity = 1;
};

// `gammaSpace` picks unity_ColorSpaceDielectricSpec (0.04 linear, 0.220916301 gamma).
MetallicSurface diffuseAndSpecularFromMetallic(scene::Vec3 albedo, double metallic, bool gammaSpace);

struct BrdfInputs {
  scene::Vec3 diffuse, specular;  // diffColor, specColor
  double oneMinusReflectivity = 1;
  double smoothness = 0.5;
  scene::Vec3 normal, view;       // unit
  scene::Vec3 lightDirection;     // unit, towards the light
  scene::Vec3 lightColor;         // C
  double lightNdotL = 0;         // light.ndotl as the shader passes it
  scene::Vec3 indirectDiffuse;    // gi.diffuse
  scene::Vec3 indirectSpecular;   // gi.specular
};

// The colour UNITY_BRDF_PBS returns (its alpha is 1).
scene::Vec3 brdfPbs(const BrdfInputs& in, bool gammaSpace);

}  // namespace prism::reference
