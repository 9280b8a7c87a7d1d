// Light classification, ordering and transitions; SH projection against
// numerical integration.

#include <gtest/gtest.h>

#include "prism/scene/image.h"
#include "prism/scene/light_assignment.h"
#include "prism/scene/spherical_harmonics.h"
#include "prism/scene/unity_textures.h"

namespace prism::scene {
namespace {

using scene::Vec3;

scene::Light point(Vec3 position, double intensity, double range = 10) {
  scene::Light l;
  l.type = scene::LightType::Point;
  l.position = position;
  l.intensity = intensity;
  l.range = range;
  return l;
}

scene::Light directional(double intensity, bool cookie = false) {
  scene::Light l;
  l.intensity = intensity;
  if (cookie) l.cookie = scene::Cookie{"cookie.png", {}, false};
  return l;
}

std::vector<size_t> indices(const std::vector<WeightedLight>& lights) {
  std::vector<size_t> out;
  for (const WeightedLight& l : lights) out.push_back(l.light);
  return out;
}

const Vec3 kCenter{0, 0, 0};
const Vec3 kHalf{0.5, 0.5, 0.5};

TEST(Falloff, MatchesTheLibraryDefinition) {
  EXPECT_DOUBLE_EQ(prism::scene::falloff(0), 1);
  EXPECT_DOUBLE_EQ(prism::scene::falloff(0.5), 1 / 13.5);
  EXPECT_DOUBLE_EQ(prism::scene::falloff(0.64), 1 / 17.0);
  EXPECT_NEAR(prism::scene::falloff(0.82), 1 / 21.5 * 0.5, 1e-15);
  EXPECT_EQ(prism::scene::falloff(1), 0);
  EXPECT_EQ(prism::scene::falloff(5), 0);
}

TEST(Reach, RangeAgainstTheNearestPointOfTheBounds) {
  EXPECT_TRUE(lightReaches(point({1.4, 0, 0}, 1, 1), kCenter, kHalf));
  EXPECT_FALSE(lightReaches(point({1.6, 0, 0}, 1, 1), kCenter, kHalf));
  EXPECT_TRUE(lightReaches(directional(1), {1e6, 0, 0}, kHalf));
}

TEST(Assignment, BrightestDirectionalIsTheMainLight) {
  scene::Scene s;
  s.lights = {directional(0.8), directional(1.0), directional(2.0, true)};
  const ObjectLighting l = assignLights(s, kCenter, kHalf);
  ASSERT_TRUE(l.mainLight);
  EXPECT_EQ(l.mainLight->light, 1u);  // the cookie light cannot be main: it has its own keyword
  EXPECT_EQ(indices(l.additive), (std::vector<size_t>{2, 0}));
}

TEST(Assignment, FourPointLightsAndADirectionalGiveFiveDraws) {
  scene::Scene s;
  s.lights = {point({1, 0, 0}, 1), point({-1, 0, 0}, 1), point({0, 1, 0}, 1), point({0, -1, 0}, 1)};
  ObjectLighting l = assignLights(s, kCenter, kHalf);
  EXPECT_FALSE(l.mainLight);
  EXPECT_EQ(l.additive.size(), 4u);
  s.lights.push_back(directional(1));
  l = assignLights(s, kCenter, kHalf);
  EXPECT_TRUE(l.mainLight);
  EXPECT_EQ(l.additive.size(), 4u);  // the main light does not count against the pixel light count
  EXPECT_TRUE(l.vertex.empty());
}

TEST(Assignment, RenderModes) {
  scene::Scene s;
  s.pixelLightCount = 1;
  s.lights = {point({1, 0, 0}, 1), point({-1, 0, 0}, 0.1), point({0, 1, 0}, 5)};
  s.lights[1].renderMode = scene::RenderMode::Important;
  s.lights[2].renderMode = scene::RenderMode::NotImportant;
  const ObjectLighting l = assignLights(s, kCenter, kHalf);
  // The important one is a pixel light beyond the count; the not-important one never.
  EXPECT_EQ(indices(l.additive), (std::vector<size_t>{1}));
  EXPECT_EQ(indices(l.vertex), (std::vector<size_t>{2, 0}));
}

TEST(Assignment, PixelThenVertexThenSh) {
  scene::Scene s;
  s.pixelLightCount = 2;
  for (int i = 0; i < 9; ++i) s.lights.push_back(point({1, 0, 0}, 10.0 - i));  // strictly decreasing importance
  s.lights.push_back(directional(0.5));
  s.lights[9].renderMode = scene::RenderMode::NotImportant;
  const ObjectLighting l = assignLights(s, kCenter, kHalf);
  EXPECT_FALSE(l.mainLight);
  EXPECT_EQ(indices(l.additive), (std::vector<size_t>{0, 1}));
  // Light 1 is the last pixel light: 9 vs 8 is within the fade band, so it
  // is shared with the vertex lights; light 5 is the last vertex light, shared with the SH.
  EXPECT_EQ(indices(l.vertex), (std::vector<size_t>{1, 2, 3, 4}));
  EXPECT_NEAR(l.additive[1].weight + l.vertex[0].weight, 1, 1e-12);
  EXPECT_GT(l.additive[1].weight, 0);
  EXPECT_LT(l.additive[1].weight, 1);
  EXPECT_EQ(indices(l.sphericalHarmonics), (std::vector<size_t>{4, 5, 6, 7, 8, 9}));
  EXPECT_NEAR(l.vertex[3].weight + l.sphericalHarmonics[0].weight, 1, 1e-12);
}

TEST(Assignment, WeightsChangeContinuouslyAsALightPassesAnother) {
  // Two point lights trade places: the total weight each one carries across
  // pixel, vertex and SH roles stays 1 and moves without jumps.
  scene::Scene s;
  s.pixelLightCount = 1;
  double lastPixelShare[2] = {-1, -1};
  for (int step = 0; step <= 100; ++step) {
    const double a = 0.5 + step / 100.0;  // 0.5 .. 1.5
    s.lights = {point({1, 0, 0}, a), point({-1, 0, 0}, 1.0)};
    const ObjectLighting l = assignLights(s, kCenter, kHalf);
    for (size_t light = 0; light < 2; ++light) {
      double pixel = 0, total = 0;
      for (const auto& w : l.additive) pixel += w.light == light ? w.weight : 0;
      for (const auto* list : {&l.additive, &l.vertex, &l.sphericalHarmonics})
        for (const auto& w : *list) total += w.light == light ? w.weight : 0;
      EXPECT_NEAR(total, 1, 1e-12);
      if (lastPixelShare[light] >= 0) {
        EXPECT_LE(std::abs(pixel - lastPixelShare[light]), 0.05) << "step " << step;
      }
      lastPixelShare[light] = pixel;
    }
  }
}

TEST(Assignment, OutOfRangeAndDisabledLightsAreSkipped) {
  scene::Scene s;
  s.lights = {point({100, 0, 0}, 1, 1), point({1, 0, 0}, 1)};
  s.lights.push_back(point({1, 0, 0}, 1));
  s.lights[2].enabled = false;
  const ObjectLighting l = assignLights(s, kCenter, kHalf);
  EXPECT_EQ(indices(l.additive), (std::vector<size_t>{1}));
}

TEST(Keywords, PerLightType) {
  EXPECT_STREQ(lightKeyword(directional(1)), "DIRECTIONAL");
  EXPECT_STREQ(lightKeyword(directional(1, true)), "DIRECTIONAL_COOKIE");
  scene::Light p = point({}, 1);
  EXPECT_STREQ(lightKeyword(p), "POINT");
  p.cookie = scene::Cookie{"", {}, true};
  EXPECT_STREQ(lightKeyword(p), "POINT_COOKIE");
  p.type = scene::LightType::Spot;
  EXPECT_STREQ(lightKeyword(p), "SPOT");
}

// --- spherical harmonics --------------------------------------------------------

Vec3 fibonacci(int s, int n) {
  const double z = 1 - (2 * s + 1.0) / n, r = std::sqrt(1 - z * z), phi = scene::kPi * (3 - std::sqrt(5.0)) * s;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

TEST(SphericalHarmonics, AmbientIsTheSameEverywhere) {
  Sh9 sh{};
  addAmbient(sh, {0.2, 0.3, 0.4});
  for (Vec3 n : {Vec3{1, 0, 0}, Vec3{0, -1, 0}, scene::normalize(Vec3{1, 2, 3})}) {
    const Vec3 v = evaluate(sh, n);
    EXPECT_NEAR(v.x, 0.2, 1e-12);
    EXPECT_NEAR(v.z, 0.4, 1e-12);
  }
}

TEST(SphericalHarmonics, DirectionalProjectionMatchesNumericalIntegration) {
  // Irradiance of a light from d is c * max(0, n.d); project that clamped
  // cosine numerically and compare with the analytic projection.
  const Vec3 d = scene::normalize(Vec3{0.3, 0.8, -0.5});
  Sh9 analytic{};
  addDirectionalLight(analytic, d, {1, 1, 1});
  const int n = 200000;
  std::array<double, 9> numeric{};
  for (int s = 0; s < n; ++s) {
    const Vec3 w = fibonacci(s, n);
    const double f = std::max(0.0, scene::dot(w, d));
    const auto y = shBasis(w);
    for (int i = 0; i < 9; ++i) numeric[i] += f * y[i] * 4 * scene::kPi / n;
  }
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(analytic[i].x, numeric[i], 2e-4) << "coefficient " << i;
}

TEST(SphericalHarmonics, EnvironmentOfUniformRadianceIsThatRadiance) {
  Sh9 sh{};
  addEnvironment(sh, [](Vec3) { return Vec3{0.5, 0.25, 1}; });
  const Vec3 v = evaluate(sh, {0, 1, 0});
  EXPECT_NEAR(v.x, 0.5, 1e-3);
  EXPECT_NEAR(v.y, 0.25, 1e-3);
  EXPECT_NEAR(v.z, 1, 1e-3);
}

TEST(SphericalHarmonics, PackingEvaluatesLikeShadeSH9) {
  Sh9 sh{};
  addAmbient(sh, {0.1, 0.2, 0.3});
  addDirectionalLight(sh, {1, 1, 0}, {0.7, 0.5, 0.2});
  addDirectionalLight(sh, {0, -0.3, 1}, {0.1, 0.9, 0.4});
  const PackedSh p = packSh(sh);
  for (int s = 0; s < 50; ++s) {
    const Vec3 n = fibonacci(s, 50);
    // ShadeSH9: dot(SHA, (n, 1)) + dot(SHB, n.xyzz * n.yzzx) + SHC * (x^2 - y^2)
    auto shade = [&](const scene::Vec4& a, const scene::Vec4& b, double c) {
      return a.x * n.x + a.y * n.y + a.z * n.z + a.w + b.x * n.x * n.y + b.y * n.y * n.z + b.z * n.z * n.z +
             b.w * n.z * n.x + c * (n.x * n.x - n.y * n.y);
    };
    const Vec3 expected = evaluate(sh, n);
    EXPECT_NEAR(shade(p.shAr, p.shBr, p.shC.x), expected.x, 1e-12);
    EXPECT_NEAR(shade(p.shAg, p.shBg, p.shC.y), expected.y, 1e-12);
    EXPECT_NEAR(shade(p.shAb, p.shBb, p.shC.z), expected.z, 1e-12);
  }
}

}  // namespace
}  // namespace prism::scene
