#include "prism/runtime/unity_light_uniforms.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "prism/scene/color_space.h"
#include "prism/scene/image.h"
#include "prism/scene/procedural_sky.h"
#include "prism/scene/unity_textures.h"

namespace prism::runtime {
namespace {

using scene::Mat4;
using scene::Vec3;
using scene::Vec4;

Vec3 linearColor(Vec3 c) { return {scene::srgbToLinear(c.x), scene::srgbToLinear(c.y), scene::srgbToLinear(c.z)}; }

// A light's colour as the shader's light uniforms take it: in the scene's colour space.
Vec3 lightColor(const scene::Scene& s, const scene::Light& light, double weight) {
  const Vec3 c = s.colorSpace == scene::ColorSpace::Linear ? linearColor(light.color) : light.color;
  return c * (light.intensity * weight);
}

std::vector<double> vec(Vec3 v, double w) { return {v.x, v.y, v.z, w}; }
std::vector<double> vec(Vec4 v) { return {v.x, v.y, v.z, v.w}; }

Mat4 rigidWorldToLight(const scene::Light& light) {
  return scene::inverse(scene::trs(light.position, light.rotation, {1, 1, 1}));
}

// Uniforms are floats: a value beyond float's range would arrive as Inf (and a
// range of 0 would make 1/range infinite and 0·1/range NaN in the matrix).
double finiteInFloat(double value) {
  const double largest = std::numeric_limits<float>::max();
  return std::isnan(value) ? 0 : std::clamp(value, -largest, largest);
}

Mat4 worldToLight(const scene::Light& light) {
  const Mat4 l = rigidWorldToLight(light);
  const double r = finiteInFloat(1 / std::max(light.range, std::numeric_limits<double>::min()));
  switch (light.type) {
    case scene::LightType::Point: return scene::scaling({r, r, r}) * l;
    case scene::LightType::Spot: {
      Mat4 p;
      p.at(0, 0) = r;
      p.at(1, 1) = r;
      p.at(2, 2) = r;
      p.at(3, 2) = finiteInFloat(2 * std::tan(light.spotAngle * scene::kPi / 360) * r);
      return p * l;
    }
    case scene::LightType::Directional: {
      const double s = 1 / light.cookieSize;
      return scene::translation({0.5, 0.5, 0}) * scene::scaling({s, s, 1}) * l;
    }
  }
  return l;
}

}  // namespace

void setLightUniforms(const scene::Scene& s, const scene::WeightedLight* weighted, PlannedDraw& draw) {
  if (!weighted) {
    draw.values["_WorldSpaceLightPos0"] = {0, 0, 1, 0};
    draw.values["_LightColor0"] = {0, 0, 0, 0};
    return;
  }
  const scene::Light& light = s.lights[weighted->light];
  draw.values["_LightColor0"] = vec(lightColor(s, light, weighted->weight), 1);
  if (light.type == scene::LightType::Directional)
    draw.values["_WorldSpaceLightPos0"] = vec(-light.forward(), 0);
  else
    draw.values["_WorldSpaceLightPos0"] = vec(light.position, 1);
  draw.matrices["unity_WorldToLight"] = worldToLight(light);
  const size_t index = weighted->light;
  const bool cookie = light.cookie.has_value();
  switch (light.type) {
    case scene::LightType::Point:
      if (cookie) {
        draw.textures["_LightTexture0"] = {TextureSource::Kind::LightCookieCube, light.cookie->image, index, false};
        draw.textures["_LightTextureB0"] = {TextureSource::Kind::Falloff, "", index, false};
      } else {
        draw.textures["_LightTexture0"] = {TextureSource::Kind::Falloff, "", index, false};
      }
      break;
    case scene::LightType::Spot:
      draw.textures["_LightTexture0"] = cookie ? TextureSource{TextureSource::Kind::LightCookie2D, light.cookie->image, index, false}
                                               : TextureSource{TextureSource::Kind::DefaultSpotCookie, "", index, false};
      draw.textures["_LightTextureB0"] = {TextureSource::Kind::Falloff, "", index, false};
      break;
    case scene::LightType::Directional:
      if (cookie) draw.textures["_LightTexture0"] = {TextureSource::Kind::LightCookie2D, light.cookie->image, index, true};
      break;
  }
}

void setVertexLights(const scene::Scene& s, const std::vector<scene::WeightedLight>& vertex, PlannedDraw& draw) {
  std::vector<double> x(4, 0), y(4, 0), z(4, 0), atten(4, 0), colors(8 * 4, 0);
  for (size_t i = 0; i < vertex.size() && i < 4; ++i) {
    const scene::Light& light = s.lights[vertex[i].light];
    x[i] = light.position.x;
    y[i] = light.position.y;
    z[i] = light.position.z;
    atten[i] = finiteInFloat(25 / (light.range * light.range));
    const Vec3 c = lightColor(s, light, vertex[i].weight);
    colors[i * 4] = c.x, colors[i * 4 + 1] = c.y, colors[i * 4 + 2] = c.z, colors[i * 4 + 3] = 1;
  }
  draw.values["unity_4LightPosX0"] = x;
  draw.values["unity_4LightPosY0"] = y;
  draw.values["unity_4LightPosZ0"] = z;
  draw.values["unity_4LightAtten0"] = atten;
  draw.values["unity_LightColor"] = colors;
}

scene::Sh9 objectSh(const scene::Scene& s, const scene::ObjectLighting& lit, Vec3 center) {
  scene::Sh9 sh{};
  if (s.ambient.sky) {
    Vec3 sunDirection, sunColor;
    skySun(s, sunDirection, sunColor);
    const scene::ProceduralSky& sky = *s.ambient.sky;
    scene::addEnvironment(sh, [&](Vec3 d) { return skyRadiance(sky, d, sunDirection, sunColor) * s.ambient.intensity; },
                             2048);
  } else {
    scene::addAmbient(sh, linearColor(s.ambient.color) * s.ambient.intensity);
  }
  for (const scene::WeightedLight& w : lit.sphericalHarmonics) {
    const scene::Light& light = s.lights[w.light];
    Vec3 toward = -light.forward();
    double attenuation = 1;
    if (light.type != scene::LightType::Directional) {
      const Vec3 d = light.position - center;
      toward = scene::normalize(d);
      attenuation = scene::falloff(scene::dot(d, d) / (light.range * light.range));
    }
    scene::addDirectionalLight(sh, toward, linearColor(light.color) * (light.intensity * attenuation * w.weight));
  }
  return sh;
}

void setSh(const scene::Sh9& sh, PlannedDraw& draw) {
  const scene::PackedSh p = scene::packSh(sh);
  draw.values["unity_SHAr"] = vec(p.shAr);
  draw.values["unity_SHAg"] = vec(p.shAg);
  draw.values["unity_SHAb"] = vec(p.shAb);
  draw.values["unity_SHBr"] = vec(p.shBr);
  draw.values["unity_SHBg"] = vec(p.shBg);
  draw.values["unity_SHBb"] = vec(p.shBb);
  draw.values["unity_SHC"] = vec(p.shC);
}

}  // namespace prism::runtime
