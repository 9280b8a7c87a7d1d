#include "prism/reference/light_source.h"
#include "prism/scene/png.h"
#include "prism/scene/unity_textures.h"
#include "prism/scene/cube_image.h"
#include "prism/scene/sampling.h"

#include <cmath>

namespace prism::reference {
namespace {

using scene::Mat4;
using scene::Vec3;
using scene::Vec4;

// Rigid world → light-local: origin at the light, +z along its forward axis.
Mat4 rigidWorldToLight(const scene::Light& light) {
  return scene::inverse(scene::translation(light.position) * scene::rotationEuler(light.rotation));
}

Mat4 lightMatrix(const scene::Light& light) {
  const Mat4 local = rigidWorldToLight(light);
  const double inverseRange = 1 / light.range;
  Mat4 m;
  switch (light.type) {
    case scene::LightType::Point:
      m = scene::scaling({inverseRange, inverseRange, inverseRange});
      break;
    case scene::LightType::Spot:
      // Rows (1/R,0,0,0), (0,1/R,0,0), (0,0,1/R,0), (0,0,2·tan(θ/2)/R,0).
      m.at(0, 0) = inverseRange;
      m.at(1, 1) = inverseRange;
      m.at(2, 2) = inverseRange;
      m.at(3, 2) = 2 * std::tan(light.spotAngle * scene::kPi / 360) * inverseRange;
      break;
    case scene::LightType::Directional: {
      const double tile = 1 / light.cookieSize;
      m = scene::translation({0.5, 0.5, 0}) * scene::scaling({tile, tile, 1});
      break;
    }
  }
  return m * local;
}

}  // namespace

std::optional<LightSource> LightSource::create(const scene::Light& light, DiagnosticList& diagnostics) {
  LightSource s;
  s.light_ = light;
  s.worldToLight_ = lightMatrix(light);
  if (light.cookie && light.type == scene::LightType::Point) {
    const scene::Cookie& c = *light.cookie;
    if (c.cross) {
      s.cookieCube_ = scene::loadCubeCross(c.image, diagnostics);
    } else {
      std::array<std::string, 6> faces;
      for (size_t i = 0; i < faces.size() && i < c.faces.size(); ++i) faces[i] = c.faces[i];
      s.cookieCube_ = scene::loadCubeFaces(faces, diagnostics);
    }
    if (!s.cookieCube_) return std::nullopt;
  } else if (light.cookie) {
    auto image = scene::loadPng(light.cookie->image, diagnostics);
    if (!image) return std::nullopt;
    s.cookie2D_ = scene::flipRows(*image);  // Unity's uv (0, 0) is the picture's bottom-left
  } else if (light.type == scene::LightType::Spot) {
    s.cookie2D_ = scene::defaultSpotCookie();
  }
  return s;
}

LightAtPoint LightSource::at(Vec3 p, const Falloff& falloff) const {
  LightAtPoint r;
  if (light_.type == scene::LightType::Directional) {
    r.direction = -light_.forward();
    if (cookie2D_) {
      const Vec4 c = worldToLight_ * Vec4{p.x, p.y, p.z, 1};
      r.attenuation = scene::sampleBilinear(*cookie2D_, c.x, c.y, true).w;
    }
    return r;
  }
  r.direction = scene::normalize(light_.position - p);
  const Vec4 c = worldToLight_ * Vec4{p.x, p.y, p.z, 1};
  const double t = c.x * c.x + c.y * c.y + c.z * c.z;
  if (light_.type == scene::LightType::Point) {
    r.attenuation = falloff(t);
    if (cookieCube_) r.attenuation *= scene::sampleCube(*cookieCube_, {c.x, c.y, c.z}).w;
    return r;
  }
  // Spot: a select, so the cookie's infinite coordinate at c.w = 0 never matters.
  r.attenuation = c.z > 0 ? scene::sampleBilinear(*cookie2D_, c.x / c.w + 0.5, c.y / c.w + 0.5, false).w * falloff(t) : 0;
  return r;
}

}  // namespace prism::reference
