// The CPU reference's parts against values worked out by hand: the
// rasterizer's fill rule, coverage and barycentrics, the BRDF, falloff,
// vertex lights, SH, the edge mask, the comparison and the two modes; and
// the Unity families' formulas (Standard 5.4, unlit, vertex-lit).

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "prism/reference/coverage.h"
#include "prism/reference/falloff.h"
#include "prism/reference/fog.h"
#include "prism/reference/light_source.h"
#include "prism/reference/rasterizer.h"
#include "prism/reference/reference_comparison.h"
#include "prism/reference/reference_renderer.h"
#include "prism/reference/sh_lighting.h"
#include "prism/reference/texel_precision.h"
#include "prism/reference/standard_brdf.h"
#include "prism/reference/unity_standard.h"
#include "prism/reference/unlit_model.h"
#include "prism/reference/vertex_lit.h"
#include "prism/reference/vertex_lights.h"
#include "prism/scene/unity_textures.h"

namespace prism::reference {
namespace {

using scene::Vec3;
using scene::Vec4;

constexpr int kSize = 8;

// A framebuffer position on the 8 × 8 target as clip coordinates with w = 1.
Vec4 at(double x, double y, double depth = 0.5) { return {x / (kSize / 2.0) - 1, y / (kSize / 2.0) - 1, depth, 1}; }

std::vector<std::pair<int, int>> covered(const std::array<Vec4, 3>& triangle, RasterState state = {CullMode::Off, true, 8}) {
  std::vector<std::pair<int, int>> out;
  rasterizeTriangle(triangle, kSize, kSize, state, [&](const Fragment& f) { out.push_back({f.x, f.y}); });
  return out;
}

TEST(ReferenceRasterizer, TwoTrianglesSharingAnEdgeCoverEveryPixelOnce) {
  // The diagonal runs through every pixel centre (i + ½, i + ½).
  auto first = covered({at(0, 0), at(8, 0), at(8, 8)});
  auto second = covered({at(0, 0), at(8, 8), at(0, 8)});
  std::set<std::pair<int, int>> all(first.begin(), first.end());
  all.insert(second.begin(), second.end());
  EXPECT_EQ(first.size() + second.size(), 64u);
  EXPECT_EQ(all.size(), 64u);
}

TEST(ReferenceRasterizer, TopAndLeftEdgesAreInsideBottomAndRightAreNot) {
  // Edges through pixel centres: top y = ½ and left x = ½ count, the
  // hypotenuse x + y = 5 (a bottom-right edge here) does not.
  const auto lower = covered({at(0.5, 0.5), at(4.5, 0.5), at(0.5, 4.5)});
  EXPECT_EQ(lower.size(), 10u);  // i + j <= 3
  // The other half of the 4 × 4 square: there the hypotenuse is a top-left edge.
  const auto upper = covered({at(4.5, 4.5), at(0.5, 4.5), at(4.5, 0.5)});
  EXPECT_EQ(upper.size(), 6u);  // i, j <= 3 and i + j >= 4
  std::set<std::pair<int, int>> all(lower.begin(), lower.end());
  all.insert(upper.begin(), upper.end());
  EXPECT_EQ(all.size(), 16u);
}

TEST(ReferenceRasterizer, ClockwiseFrontFacesAndCulling) {
  // Framebuffer (0,0) (8,0) (0,8): Vulkan's area is −32, clockwise, so front-facing.
  const std::array<Vec4, 3> t = {at(0, 0), at(8, 0), at(0, 8)};
  EXPECT_EQ(covered(t, {CullMode::Back, true, 8}).size(), 28u);  // centres with i + j <= 6; the hypotenuse is bottom-right
  EXPECT_TRUE(covered(t, {CullMode::Front, true, 8}).empty());
  EXPECT_TRUE(covered(t, {CullMode::Back, false, 8}).empty());  // mirrored: counter-clockwise fronts
  bool front = false;
  rasterizeTriangle(t, kSize, kSize, {CullMode::Off, true, 8}, [&](const Fragment& f) { front = f.frontFacing; });
  EXPECT_TRUE(front);
}

TEST(ReferenceRasterizer, PerspectiveCorrectWeightsProjectToThePixelCentre) {
  // Interpolating the clip position with the weights and dividing by w must give the pixel centre.
  const std::array<Vec4, 3> clip = {Vec4{-0.9 * 1, -0.8 * 1, 0.1, 1}, Vec4{0.9 * 4, -0.7 * 4, 2.0, 4},
                                    Vec4{0.1 * 2, 0.95 * 2, 1.0, 2}};
  size_t fragments = 0;
  rasterizeTriangle(clip, kSize, kSize, {CullMode::Off, true, 0}, [&](const Fragment& f) {
    Vec4 p;
    for (int i = 0; i < 3; ++i) {
      p.x += f.weights[i] * clip[i].x;
      p.y += f.weights[i] * clip[i].y;
      p.w += f.weights[i] * clip[i].w;
    }
    EXPECT_NEAR((p.x / p.w + 1) * kSize / 2, f.x + 0.5, 1e-12);
    EXPECT_NEAR((p.y / p.w + 1) * kSize / 2, f.y + 0.5, 1e-12);
    EXPECT_NEAR(f.weights[0] + f.weights[1] + f.weights[2], 1, 1e-12);
    ++fragments;
  });
  EXPECT_GT(fragments, 10u);
}

TEST(ReferenceRasterizer, ClipsAtTheNearPlane) {
  // One vertex behind the near plane (z < 0): only depths in [0, 1] reach the target.
  const std::array<Vec4, 3> clip = {Vec4{-0.5, -0.5, -1, 1}, Vec4{0.5, -0.5, 0.5, 1}, Vec4{0, 0.5, 0.5, 1}};
  size_t fragments = 0;
  rasterizeTriangle(clip, kSize, kSize, {CullMode::Off, true, 0}, [&](const Fragment& f) {
    EXPECT_GE(f.depth, 0);
    ++fragments;
  });
  EXPECT_GT(fragments, 0u);
}

TEST(ReferenceBrdf, HeadOnRoughDielectricByHand) {
  // l = v = n, smoothness 0: a = 1, nl = nv = lh = nh = 1, fd90 = 2.5, diffuse term 1,
  // V = 0.5 / (2 + 1e-5), D = 1/π / (1 + 1e-7), specular = V·D·π, F = specColor.
  const MetallicSurface s = diffuseAndSpecularFromMetallic({0.8, 0.6, 0.4}, 0, false);
  EXPECT_NEAR(s.specular.x, 0.04, 1e-15);
  EXPECT_NEAR(s.oneMinusReflectivity, 0.96, 1e-15);
  EXPECT_NEAR(s.diffuse.y, 0.6 * 0.96, 1e-15);
  BrdfInputs in;
  in.diffuse = s.diffuse;
  in.specular = s.specular;
  in.oneMinusReflectivity = s.oneMinusReflectivity;
  in.smoothness = 0;
  in.normal = in.view = in.lightDirection = {0, 0, 1};
  in.lightColor = {2, 2, 2};
  in.lightNdotL = 1;
  const double specular = 0.5 / (2 + 1e-5) / (1 + 1e-7);
  const Vec3 linear = brdfPbs(in, false);
  EXPECT_NEAR(linear.x, 0.8 * 0.96 * 2 + specular * 2 * 0.04, 1e-12);
  // Gamma space: the specular term is square-rooted, and the dielectric is 0.220916301.
  const MetallicSurface g = diffuseAndSpecularFromMetallic({0.8, 0.6, 0.4}, 0, true);
  in.diffuse = g.diffuse;
  in.specular = g.specular;
  in.oneMinusReflectivity = g.oneMinusReflectivity;
  EXPECT_NEAR(brdfPbs(in, true).x, 0.8 * (1 - 0.220916301) * 2 + std::sqrt(specular) * 2 * 0.220916301, 1e-12);
}

TEST(ReferenceBrdf, NoLightLeavesTheIndirectDiffuse) {
  BrdfInputs in;
  in.diffuse = {0.5, 0.5, 0.5};
  in.specular = {0.22, 0.22, 0.22};
  in.normal = in.view = {0, 1, 0};
  in.lightDirection = {0, 0, 1};
  in.indirectDiffuse = {0.2, 0.3, 0.4};
  EXPECT_NEAR(brdfPbs(in, true).z, 0.5 * 0.4, 1e-15);
}

TEST(ReferenceFalloff, ExactAndAsTheTableReadsIt) {
  EXPECT_EQ(exactFalloff(0), 1);
  EXPECT_NEAR(exactFalloff(0.64), 1.0 / 17, 1e-15);
  EXPECT_NEAR(exactFalloff(0.64 + 1e-12), 1.0 / 17, 1e-9);  // continuous where the fade starts
  EXPECT_EQ(exactFalloff(1), 0);
  const Falloff table(true, 1024);
  for (int i : {0, 100, 700, 1022}) {
    const double t = (i + 0.5) / 1024;
    EXPECT_NEAR(table(t), static_cast<float>(exactFalloff(t)), 1e-15) << i;  // texel centres
  }
  EXPECT_EQ(table(1 - 0.5 / 1024), 0);
  EXPECT_NEAR(table(0), static_cast<float>(exactFalloff(0.5 / 1024)), 1e-15);  // clamped to T[0] ≈ 0.988
  EXPECT_LT(table(0), 0.99);
}

TEST(ReferenceVertexLights, Shade4PointLightsByHand) {
  // A light 2 units along the normal, range 10: cos 1, 1/(1 + 4·0.25) = 0.5.
  const Vec3 c = shadeFourPointLights({{{0, 2, 0}, {1, 0.5, 0.25}, 0.25}}, {0, 0, 0}, {0, 1, 0});
  EXPECT_NEAR(c.x, 0.5, 1e-15);
  EXPECT_NEAR(c.z, 0.125, 1e-15);
  // A light on the vertex: the clamp keeps it finite.
  EXPECT_TRUE(std::isfinite(shadeFourPointLights({{{0, 0, 0}, {1, 1, 1}, 1}}, {0, 0, 0}, {0, 1, 0}).x));
}

TEST(ReferenceSh, UniformAndDirectionalLight) {
  ShLighting uniform;
  uniform.addUniform({0.2, 0.3, 0.4});
  EXPECT_NEAR(uniform.evaluate({0.6, 0, 0.8}).y, 0.3, 1e-14);
  // A light from +y: Σ_l Â_l (2l+1)/4π P_l(cos γ) = 1.0625 facing it, 0.0625 facing away.
  ShLighting light;
  light.addLight({0, 1, 0}, {1, 1, 1});
  EXPECT_NEAR(light.evaluate({0, 1, 0}).x, 1.0625, 1e-12);
  EXPECT_NEAR(light.evaluate({0, -1, 0}).x, 0.0625, 1e-12);
  EXPECT_NEAR(shadeSh9(light, {0, 1, 0}, true).x, 1.055 * std::pow(1.0625, 1 / 2.4) - 0.055, 1e-12);
}

TEST(ReferenceLightSource, SpotOnItsAxisAndBehind) {
  scene::Light spot;
  spot.type = scene::LightType::Spot;
  spot.position = {0, 4, 0};
  spot.rotation = {90, 0, 0};  // shining down
  spot.range = 8;
  DiagnosticList d;
  const auto source = LightSource::create(spot, d);
  ASSERT_TRUE(source);
  const LightAtPoint below = source->at({0, 2, 0}, Falloff(false));
  EXPECT_NEAR(below.direction.y, 1, 1e-12);
  EXPECT_NEAR(below.attenuation, exactFalloff(4.0 / 64), 1e-6);  // the default cookie is 1 in its centre
  EXPECT_EQ(source->at({0, 6, 0}, Falloff(false)).attenuation, 0);
}

Coverage coverageOf(int w, int h, std::vector<int32_t> objects) {
  Coverage c;
  c.width = w;
  c.height = h;
  c.object = objects;
  c.surface.assign(objects.size(), 0);
  c.triangle.assign(objects.size(), 0);
  c.depth.assign(objects.size(), 0.5);
  c.runnerUpDepth.assign(objects.size(), 1.0);
  return c;
}

TEST(ReferenceCoverage, EdgeMaskMarksBothSidesOfASilhouetteAndDepthTies) {
  // 5 × 1: background, background, object, object, object.
  Coverage c = coverageOf(5, 1, {-1, -1, 0, 0, 0});
  EXPECT_EQ(edgeMask(c), (std::vector<uint8_t>{0, 1, 1, 0, 0}));
  c.runnerUpDepth[4] = 0.5 + kDepthTieTolerance / 2;  // another surface nearly as near
  EXPECT_EQ(edgeMask(c), (std::vector<uint8_t>{0, 1, 1, 1, 1}));
}

ReferenceImage flatReference(int w, int h, Vec3 color) {
  ReferenceImage r;
  r.width = w;
  r.height = h;
  r.color.assign(static_cast<size_t>(w) * h, color);
  r.coverage = coverageOf(w, h, std::vector<int32_t>(static_cast<size_t>(w) * h, 0));
  return r;
}

TEST(ReferenceComparison, StepsLinearErrorNonFiniteAndMask) {
  const ReferenceImage ref = flatReference(4, 4, {0.5, 0.5, 0.5});
  scene::Image gpu = scene::solidImage(4, 4, 0.5, 0.5, 0.5, 1);
  const ReferenceComparison same = compareWithReference(gpu, ref, {});
  EXPECT_EQ(same.metrics.maxSteps, 0);
  EXPECT_TRUE(std::isinf(same.metrics.psnr));
  EXPECT_EQ(same.metrics.compared, 16u);

  gpu.texel(2, 1)[1] = static_cast<float>(0.5 + 3.0 / 255);
  const ReferenceComparison off = compareWithReference(gpu, ref, {2, true});
  EXPECT_NEAR(off.metrics.maxSteps, 3, 1e-4);
  EXPECT_EQ(off.metrics.worstX, 2);
  EXPECT_EQ(off.metrics.worstY, 1);
  EXPECT_EQ(off.metrics.overThreshold, 1u);
  EXPECT_GT(off.metrics.maxLinear, 0.005);  // gamma scene: decoded before differencing

  gpu.texel(0, 0)[0] = std::nanf("");
  const ReferenceComparison nan = compareWithReference(gpu, ref, {});
  EXPECT_EQ(nan.metrics.nonFinite, 1u);
  EXPECT_TRUE(std::isnan(nan.errorSteps[0]));
}

scene::Scene twoSphereScene() {
  scene::Scene s;
  s.width = 48;
  s.height = 32;
  s.camera.position = {0, 1, -4};
  s.camera.rotation = {10, 0, 0};
  s.ambient.color = {0.2, 0.2, 0.25};
  for (double x : {-0.7, 0.7}) {
    scene::Object o;
    o.mesh.primitive = "sphere";
    o.position = {x, 0.5, 0};
    s.objects.push_back(o);
  }
  scene::Light sun;
  sun.name = "Sun";
  s.lights.push_back(sun);
  return s;
}

double largestDifference(const ReferenceImage& a, const ReferenceImage& b) {
  double d = 0;
  for (size_t i = 0; i < a.color.size(); ++i)
    d = std::max({d, std::abs(a.color[i].x - b.color[i].x), std::abs(a.color[i].y - b.color[i].y),
                  std::abs(a.color[i].z - b.color[i].z)});
  return d;
}

TEST(ReferenceModes, GroundTruthDiffersOnlyWhereTheVariantApproximates) {
  scene::Scene s = twoSphereScene();
  const std::vector<StandardMaterial> materials(2);
  ReferenceOptions truth;
  truth.lighting = LightingApproximations::groundTruth();
  DiagnosticList d;
  // One directional light and a flat ambient: nothing is approximated.
  auto same = renderReference(s, materials, {}, d);
  auto exact = renderReference(s, materials, truth, d);
  ASSERT_TRUE(same && exact);
  EXPECT_LT(largestDifference(*same, *exact), 1e-12);
  EXPECT_GT(same->coverage.coveredPixels(), 60u);

  // Point lights as vertex lights: per-vertex diffuse without range against per pixel.
  s.pixelLightCount = 0;
  for (double x : {-2.0, 2.0}) {
    scene::Light lamp;
    lamp.type = scene::LightType::Point;
    lamp.position = {x, 1.5, -1};
    lamp.range = 4;
    s.lights.push_back(lamp);
  }
  same = renderReference(s, materials, {}, d);
  exact = renderReference(s, materials, truth, d);
  ASSERT_TRUE(same && exact);
  EXPECT_GT(largestDifference(*same, *exact), 0.01);
  EXPECT_FALSE(d.hasErrors());
}

TEST(UnityFamilies, UnityGammaCurvesAreFiveFourSApproximationsNotTheExactSrgbCurve) {
  // GammaToLinearSpace(0.5) = 0.5·(0.5·(0.5·0.305306011 + 0.682171111) + 0.012522878).
  EXPECT_NEAR(unityGammaToLinear({0.5, 0.5, 0.5}).x, 0.5 * (0.5 * (0.5 * 0.305306011 + 0.682171111) + 0.012522878), 1e-15);
  // LinearToGammaSpace: 1.055·x^0.416666667 − 0.055, 0 below zero (not 12.92·x near 0).
  EXPECT_NEAR(unityLinearToGamma({0.001, 0, -1}).x, 1.055 * std::pow(0.001, 0.416666667) - 0.055, 1e-15);
  EXPECT_EQ(unityLinearToGamma({0.001, 0, -1}).y, 0);
  EXPECT_EQ(unityLinearToGamma({0.001, 0, -1}).z, 0);
}

TEST(UnityFamilies, ShSplitsIntoUnitysL0L1AndL2Parts) {
  ShLighting sh;
  sh.addUniform({0.2, 0.3, 0.4});
  sh.addLight({0.3, 1, -0.5}, {1, 0.5, 0.25});
  for (const Vec3 n : {Vec3{0, 1, 0}, scene::normalize(Vec3{0.4, -0.2, 0.9})}) {
    const Vec3 sum = sh.evaluateL0L1(n) + sh.evaluateL2(n);
    EXPECT_NEAR(sum.x, sh.evaluate(n).x, 1e-14);
    EXPECT_NEAR(sum.z, sh.evaluate(n).z, 1e-14);
  }
  // A flat ambient has no L2 part.
  ShLighting flat;
  flat.addUniform({0.5, 0.5, 0.5});
  EXPECT_NEAR(flat.evaluateL2({0, 0, 1}).x, 0, 1e-15);
}

TEST(UnityFamilies, StandardSetupsFollowUnity54) {
  UnityMaterial m;
  m.color = {0.8, 0.4, 0.2, 0.5};
  m.metallic = 0.25;
  // Metallic, linear: specColor = lerp(0.04, albedo, m), oneMinusReflectivity = 0.96 − m·0.96.
  StandardSurface s = standardSurface(m, {1, 1, 1, 1}, false, false);
  EXPECT_NEAR(s.specular.x, 0.04 + 0.25 * (0.8 - 0.04), 1e-15);
  EXPECT_NEAR(s.oneMinusReflectivity, 0.96 - 0.25 * 0.96, 1e-15);
  EXPECT_NEAR(s.diffuse.y, 0.4 * s.oneMinusReflectivity, 1e-15);
  EXPECT_EQ(s.alpha, 1);  // opaque: OutputForward sets alpha 1
  // Specular: monochrome energy conservation by the largest channel.
  m.specColor = {0.3, 0.6, 0.1};
  s = standardSurface(m, {1, 1, 1, 1}, true, false);
  EXPECT_NEAR(s.oneMinusReflectivity, 0.4, 1e-15);
  EXPECT_NEAR(s.diffuse.x, 0.8 * 0.4, 1e-15);
  // _ALPHATEST_ON clips below _Cutoff (texel alpha × _Color.a).
  m.alphaTest = true;
  m.cutoff = 0.3;
  EXPECT_TRUE(standardSurface(m, {1, 1, 1, 0.5}, true, false).clipped);
  EXPECT_FALSE(standardSurface(m, {1, 1, 1, 0.7}, true, false).clipped);
}

TEST(UnityFamilies, Brdf1Of54ClampsNdotVAndDropsSpecularForBlackSpecColor) {
  BrdfInputs in;
  in.diffuse = {0.5, 0.5, 0.5};
  in.specular = {0.04, 0.04, 0.04};
  in.oneMinusReflectivity = 0.96;
  in.smoothness = 0.6;
  in.normal = {0, 0, 1};
  in.view = scene::normalize(Vec3{0, 0.3, -1});  // behind the surface: n·v < 0
  in.lightDirection = scene::normalize(Vec3{0.2, 0.3, 1});
  in.lightNdotL = scene::dot(in.normal, in.lightDirection);
  in.lightColor = {1, 1, 1};
  in.indirectSpecular = {0.2, 0.2, 0.2};
  // The library's model takes |n·v|, 5.4 max(0, n·v): the results differ.
  EXPECT_GT(std::abs(brdf1Unity54(in, false).x - brdfPbs(in, false).x), 1e-3);
  in.view = scene::normalize(Vec3{0.1, -0.2, 1});
  in.specular = {0, 0, 0};
  in.indirectSpecular = {};
  // Black specColor: no direct specular, so only Disney diffuse remains.
  const Vec3 c = brdf1Unity54(in, false);
  BrdfInputs diffuseOnly = in;
  diffuseOnly.lightColor = {};
  EXPECT_GT(c.x, 0);
  EXPECT_NEAR(brdf1Unity54(diffuseOnly, false).x, 0, 1e-15);
  EXPECT_NEAR(glossyEnvironmentLod(0.5), 0.5 * (1.7 - 0.35) * 6, 1e-15);
}

TEST(UnityFamilies, UnlitRecipesOfTheBuiltIns) {
  UnityMaterial m;
  m.color = {0.5, 0.25, 1, 0.5};
  m.tintColor = {0.5, 0.5, 0.5, 0.5};
  m.cutoff = 0.6;
  const Vec4 texel{0.8, 0.6, 0.4, 0.5};
  EXPECT_EQ(shadeUnlit(*builtinUnlitRecipe("Unlit/Texture"), m, texel, {1, 1, 1, 1}).color.w, 1);
  EXPECT_EQ(shadeUnlit(*builtinUnlitRecipe("Unlit/Color"), m, texel, {1, 1, 1, 1}).color.y, 0.25);
  EXPECT_EQ(shadeUnlit(*builtinUnlitRecipe("Unlit/Transparent"), m, texel, {1, 1, 1, 1}).color.w, 0.5);
  EXPECT_TRUE(shadeUnlit(*builtinUnlitRecipe("Unlit/Transparent Cutout"), m, texel, {1, 1, 1, 1}).clipped);
  // Particles: 2 · vertex colour · _TintColor · tex.
  const UnlitFragment p = shadeUnlit(*builtinUnlitRecipe("Particles/Additive"), m, texel, {1, 0.5, 1, 1});
  EXPECT_NEAR(p.color.y, 2 * 0.5 * 0.5 * 0.6, 1e-15);
  EXPECT_FALSE(builtinUnlitRecipe("Legacy Shaders/VertexLit"));
}

TEST(UnityFamilies, VertexLitLightsAPointInFrontAndDoublesTheTexture) {
  UnityMaterial m;
  m.color = {0.5, 0.5, 0.5, 1};
  m.specColor = {0, 0, 0};
  VertexLitLight point;
  point.position = {0, 0, -1, 1};  // 1 in front of a vertex at the origin of view space
  point.color = {1, 1, 1};
  point.attenuation = {-1, 1, 25.0 / 16, 16};  // range 4
  const VertexLitColors c = shadeVertexLit({point}, {0.2, 0.2, 0.2}, {0, 0, 0}, {0, 0, -1}, m);
  // Ambient: _Color · ambient/2; the light: _Color · 1 · ½ · 1/(1 + 25/16) (Unity 5
  // halves its light colours for fixed-function lighting).
  EXPECT_NEAR(c.primary.x, 0.5 * 0.1 + 0.5 * 0.5 / (1 + 25.0 / 16), 1e-15);
  EXPECT_NEAR(vertexLitFragment({0.5, 0.5, 0.5, 1}, c).x, 0.5 * c.primary.x * 2, 1e-15);
  // Each combiner stage clamps: a bright texel times a bright primary stays 1.
  EXPECT_EQ(vertexLitFragment({1, 1, 1, 1}, {{0.9, 0.9, 0.9}, {0.5, 0.5, 0.5}}).x, 1);
  // Beyond the range the light is cut off.
  point.position = {0, 0, -5, 1};
  EXPECT_NEAR(shadeVertexLit({point}, {0.2, 0.2, 0.2}, {0, 0, 0}, {0, 0, -1}, m).primary.x, 0.05, 1e-15);
}

// An Unlit/Texture material showing `picture` (row 0 at the top), as the
// renderer uploads it: bottom row first.
ReferenceMaterial unlitTexture(const scene::Image& picture) {
  ReferenceMaterial m;
  m.model = ShadingModel::Unlit;
  m.unlit = *builtinUnlitRecipe("Unlit/Texture");
  m.unity.mainTex = scene::flipRows(picture);
  return m;
}

// A quad filling an orthographic view of its size: every pixel centre lands
// on a texel centre, so the reference shows the picture texel for texel, upright.
TEST(ReferenceCamera, OrthographicQuadShowsItsTextureTexelForTexelUpright) {
  constexpr int kTexels = 8;
  scene::Image picture = scene::blankImage(kTexels, kTexels);
  for (int y = 0; y < kTexels; ++y)
    for (int x = 0; x < kTexels; ++x) {
      float* t = picture.texel(x, y);
      t[0] = x / 8.0f, t[1] = y / 8.0f, t[2] = (x + y) % 2 ? 1.0f : 0.25f, t[3] = 1;
    }
  scene::Scene s;
  s.width = s.height = kTexels;
  s.camera.position = {0, 0, -1};
  s.camera.orthographic = true;
  s.camera.orthographicSize = 0.5;  // half the quad's height
  scene::Object quad;
  quad.mesh.primitive = "quad";
  s.objects.push_back(quad);
  DiagnosticList d;
  const auto image = renderReference(s, std::vector<ReferenceMaterial>{unlitTexture(picture)}, {}, d);
  ASSERT_TRUE(image) << (d.empty() ? "" : d.items()[0].message);
  EXPECT_EQ(image->coverage.coveredPixels(), static_cast<size_t>(kTexels * kTexels));
  for (int y = 0; y < kTexels; ++y)
    for (int x = 0; x < kTexels; ++x) {
      const float* t = picture.texel(x, y);
      const Vec3 c = image->at(x, y);
      EXPECT_NEAR(c.x, t[0], 1e-12) << x << "," << y;
      EXPECT_NEAR(c.y, t[1], 1e-12) << x << "," << y;
      EXPECT_NEAR(c.z, t[2], 1e-12) << x << "," << y;
    }
  // A perspective camera at the same place sees the quad smaller than the view.
  s.camera.orthographic = false;
  s.camera.fieldOfView = 90;
  const auto perspective = renderReference(s, std::vector<ReferenceMaterial>{unlitTexture(picture)}, {}, d);
  ASSERT_TRUE(perspective);
  EXPECT_LT(perspective->coverage.coveredPixels(), static_cast<size_t>(kTexels * kTexels));
}

// A texture of two black and two white texels, two pixels per texel: the
// allowance is what ±1/256 texel (8 sub-texel bits) and ±1/256 pixel (8
// sub-pixel bits) move the ramps between a black and a white texel by, and
// nothing where both neighbours are alike.
TEST(ReferenceTexelPrecision, TheAllowanceIsTheRampsChangeUnderSubTexelAndSubPixelMoves) {
  constexpr int kPixels = 8;
  scene::Image picture = scene::blankImage(4, 1);
  for (int x = 0; x < 4; ++x) {
    float* t = picture.texel(x, 0);
    t[0] = t[1] = t[2] = x < 2 ? 0.0f : 1.0f;
    t[3] = 1;
  }
  scene::Scene s;
  s.width = s.height = kPixels;
  s.camera.position = {0, 0, -1};
  s.camera.orthographic = true;
  s.camera.orthographicSize = 0.5;
  scene::Object quad;
  quad.mesh.primitive = "quad";
  s.objects.push_back(quad);
  const std::vector<ReferenceMaterial> materials{unlitTexture(picture)};
  DiagnosticList d;
  const auto loaded = LoadedReferenceScene::load(s, materials, d);
  ASSERT_TRUE(loaded);
  const ReferenceImage image = loaded->render({});
  const std::vector<float> allowance = texelPrecisionAllowance(*loaded, {}, image, 8);
  // Texel space x = pixel / 2 − 0.25: pixels 0, 3, 4 and 7 lie between a black and a white texel (7 and 0 by repeat).
  const double ramp = 255.0 / 256 + 255.0 / 512;  // a 1/256-texel move, plus a 1/256-pixel move of 1/512 texel
  for (int y = 0; y < kPixels; ++y)
    for (int x = 0; x < kPixels; ++x) {
      const bool between = x == 0 || x == 3 || x == 4 || x == 7;
      EXPECT_NEAR(allowance[static_cast<size_t>(y) * kPixels + x], between ? ramp : 0.0, 1e-4) << x << "," << y;
    }
}

TEST(ReferenceComparison, APixelWithinItsAllowanceCountsApartFromThoseOverIt) {
  const ReferenceImage ref = flatReference(4, 4, {0.5, 0.5, 0.5});
  scene::Image gpu = scene::solidImage(4, 4, 0.5, 0.5, 0.5, 1);
  gpu.texel(1, 1)[0] = static_cast<float>(0.5 + 3.0 / 255);
  gpu.texel(3, 2)[2] = static_cast<float>(0.5 + 2.5 / 255);
  std::vector<float> allowance(16, 0);
  allowance[1 * 4 + 1] = 1.5f;  // 2 + 1.5 covers the 3 steps there
  const ReferenceComparison r = compareWithReference(gpu, ref, {2, true, &allowance});
  EXPECT_EQ(r.metrics.withinAllowance, 1u);
  EXPECT_EQ(r.metrics.overThreshold, 1u);
  EXPECT_EQ(r.metrics.worstOverX, 3);
  EXPECT_EQ(r.metrics.worstOverY, 2);
  EXPECT_NEAR(r.metrics.worstOverSteps, 2.5, 1e-4);
  // The largest error stays the largest error, allowed or not.
  EXPECT_NEAR(r.metrics.maxSteps, 3, 1e-4);
  EXPECT_EQ(r.metrics.worstX, 1);
}

// The particles multiply the vertex colour: the mesh's (white for a
// primitive) times the object's `color`, as the renderer passes it.
TEST(ReferenceCamera, ParticlesMultiplyTheObjectsVertexColour) {
  scene::Scene s;
  s.width = s.height = 4;
  s.camera.position = {0, 0, -1};
  s.camera.orthographic = true;
  s.camera.orthographicSize = 0.5;
  scene::Object quad;
  quad.mesh.primitive = "quad";
  quad.color = {0.5, 1, 0.25, 1};
  s.objects.push_back(quad);
  ReferenceMaterial m;
  m.model = ShadingModel::Unlit;
  m.unlit = *builtinUnlitRecipe("Particles/Alpha Blended");
  m.unity.mainTex = scene::solidImage(2, 2, 0.8, 0.8, 0.8, 1);
  m.unity.tintColor = {0.5, 0.5, 0.5, 1};
  DiagnosticList d;
  const auto image = renderReference(s, std::vector<ReferenceMaterial>{m}, {}, d);
  ASSERT_TRUE(image);
  const Vec3 c = image->at(1, 1);  // 2 · vertex colour · _TintColor · tex (a float texel)
  EXPECT_NEAR(c.x, 2 * 0.5 * 0.5 * 0.8, 1e-7);
  EXPECT_NEAR(c.y, 2 * 1 * 0.5 * 0.8, 1e-7);
  EXPECT_NEAR(c.z, 2 * 0.25 * 0.5 * 0.8, 1e-7);
}

TEST(ReferenceFog, UnitysFactorsByHand) {
  scene::Fog fog;
  fog.mode = scene::FogMode::Linear;
  fog.start = 2, fog.end = 12;
  EXPECT_NEAR(unityFogFactor(fog, 7), 0.5, 1e-15);
  EXPECT_NEAR(unityFogFactor(fog, 14), -0.2, 1e-15);  // saturated by applyFog
  fog.mode = scene::FogMode::Exp;
  fog.density = 0.1;
  EXPECT_NEAR(unityFogFactor(fog, 5), std::exp(-0.5), 1e-15);
  fog.mode = scene::FogMode::Exp2;
  EXPECT_NEAR(unityFogFactor(fog, 5), std::exp(-0.25), 1e-15);
  EXPECT_NEAR(applyFog({1, 0, 0}, {0, 0, 1}, 0.25).x, 0.25, 1e-15);
  EXPECT_NEAR(applyFog({1, 0, 0}, {0, 0, 1}, -1).z, 1, 1e-15);
}

}  // namespace
}  // namespace prism::reference
