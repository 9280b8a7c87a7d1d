#include "prism/reference/standard_brdf.h"

#include <algorithm>
#include <cmath>

namespace prism::reference {
namespace {

using scene::Vec3;

double clamp01(double x) { return std::min(std::max(x, 0.0), 1.0); }
double pow5(double x) { return x * x * x * x * x; }

constexpr double kDielectricLinear = 0.04;
constexpr double kDielectricGamma = 0.220916301;

}  // namespace

MetallicSurface diffuseAndSpecularFromMetallic(Vec3 albedo, double metallic, bool gammaSpace) {
  const double d = gammaSpace ? kDielectricGamma : kDielectricLinear;
  const Vec3 dielectric{d, d, d};
  MetallicSurface s;
  s.specular = dielectric + metallic * (albedo - dielectric);
  s.oneMinusReflectivity = (1 - d) * (1 - metallic);
  s.diffuse = albedo * s.oneMinusReflectivity;
  return s;
}

Vec3 brdfPbs(const BrdfInputs& in, bool gammaSpace) {
  const Vec3 n = in.normal, v = in.view, l = in.lightDirection;
  const double p = 1 - in.smoothness;  // perceptual roughness
  const Vec3 sum = l + v;
  const Vec3 h = sum / std::sqrt(std::max(scene::dot(sum, sum), 1e-6));
  const double nl = clamp01(in.lightNdotL);
  const double nh = clamp01(scene::dot(n, h));
  const double nv = clamp01(std::abs(scene::dot(n, v)));
  const double lh = clamp01(scene::dot(l, h));

  // Disney diffuse.
  const double fd90 = 0.5 + 2 * lh * lh * p;
  const double diffuseTerm = (1 + (fd90 - 1) * pow5(1 - nl)) * (1 + (fd90 - 1) * pow5(1 - nv)) * nl;

  // GGX with the Smith joint visibility term.
  const double a = p * p;
  const double lambdaV = nl * (nv * (1 - a) + a);
  const double lambdaL = nv * (nl * (1 - a) + a);
  const double visibility = 0.5 / (lambdaV + lambdaL + 1e-5);
  const double dd = nh * nh * (a * a - 1) + 1;
  const double distribution = (1 / scene::kPi) * (a * a) / (dd * dd + 1e-7);
  double specularTerm = visibility * distribution * scene::kPi;
  if (gammaSpace) specularTerm = std::sqrt(std::max(1e-4, specularTerm));
  specularTerm = std::max(0.0, specularTerm * nl);

  const double surfaceReduction = gammaSpace ? 1 - 0.28 * a * p : 1 / (a * a + 1);
  const double grazing = clamp01(in.smoothness + (1 - in.oneMinusReflectivity));
  const Vec3 one{1, 1, 1};
  const Vec3 fresnel = in.specular + (one - in.specular) * pow5(1 - lh);
  const Vec3 fresnelLerp = in.specular + (Vec3{grazing, grazing, grazing} - in.specular) * pow5(1 - nv);

  return in.diffuse * (in.indirectDiffuse + in.lightColor * diffuseTerm) + specularTerm * (in.lightColor * fresnel) +
         surfaceReduction * (in.indirectSpecular * fresnelLerp);
}

}  // namespace prism::reference
