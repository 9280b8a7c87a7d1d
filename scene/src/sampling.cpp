#include "prism/scene/sampling.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace prism::scene {

using scene::Vec3;
using scene::Vec4;

CubeFaceCoord cubeFaceCoord(Vec3 r) {
  const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
  int face;
  double sc, tc, ma;
  if (az >= ax && az >= ay) {
    face = r.z >= 0 ? 4 : 5;
    sc = r.z >= 0 ? r.x : -r.x;
    tc = -r.y;
    ma = az;
  } else if (ay >= ax) {
    face = r.y >= 0 ? 2 : 3;
    sc = r.x;
    tc = r.y >= 0 ? r.z : -r.z;
    ma = ay;
  } else {
    face = r.x >= 0 ? 0 : 1;
    sc = r.x >= 0 ? -r.z : r.z;
    tc = -r.y;
    ma = ax;
  }
  return {face, 0.5 * (sc / ma + 1), 0.5 * (tc / ma + 1)};
}

namespace {

// The direction of the point (sc, tc) on face `face`'s plane at unit distance
// (the inverse of the table in cubeFaceCoord).
Vec3 faceDirection(int face, double sc, double tc) {
  switch (face) {
    case 0:
      return {1, -tc, -sc};
    case 1:
      return {-1, -tc, sc};
    case 2:
      return {sc, 1, tc};
    case 3:
      return {sc, -1, -tc};
    case 4:
      return {sc, -tc, 1};
    default:
      return {-sc, -tc, -1};
  }
}

// Texel (i, j) of `face`, with Vulkan's cube map edge handling for texels at
// most one texel beyond the face (all a 2×2 linear footprint can reach).
Vec4 cubeTexel(const CubeImage& cube, int face, int i, int j) {
  const int n = cube.faces[0].width;
  const bool iIn = i >= 0 && i < n, jIn = j >= 0 && j < n;
  if (iIn && jIn) return cube.faces[static_cast<size_t>(face)].at(i, j);
  if (!iIn && !jIn) {
    // Corner: the average of the three texels that meet there.
    const int ic = std::clamp(i, 0, n - 1), jc = std::clamp(j, 0, n - 1);
    const Vec4 a = cubeTexel(cube, face, ic, jc), b = cubeTexel(cube, face, i, jc), c = cubeTexel(cube, face, ic, j);
    return {(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3, (a.w + b.w + c.w) / 3};
  }
  // Edge: fold the texel centre, which lies `over` beyond the edge on this
  // face's plane, onto the neighbouring face, `over` away from the same edge.
  double sc = 2 * (i + 0.5) / n - 1, tc = 2 * (j + 0.5) / n - 1;
  double over;
  if (!iIn) {
    over = std::abs(sc) - 1;
    sc = sc > 0 ? 1 : -1;
  } else {
    over = std::abs(tc) - 1;
    tc = tc > 0 ? 1 : -1;
  }
  Vec3 d = faceDirection(face, sc, tc);
  // Shrink this face's axis component (magnitude 1) by the overhang.
  if (face < 2)
    d.x *= 1 - over;
  else if (face < 4)
    d.y *= 1 - over;
  else
    d.z *= 1 - over;
  const CubeFaceCoord c = cubeFaceCoord(d);
  const int ni = std::clamp(static_cast<int>(std::floor(c.s * n)), 0, n - 1);
  const int nj = std::clamp(static_cast<int>(std::floor(c.t * n)), 0, n - 1);
  return cube.faces[static_cast<size_t>(c.face)].at(ni, nj);
}

Vec4 blend(Vec4 t00, Vec4 t10, Vec4 t01, Vec4 t11, double a, double b) {
  const double w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
  return {w00 * t00.x + w10 * t10.x + w01 * t01.x + w11 * t11.x, w00 * t00.y + w10 * t10.y + w01 * t01.y + w11 * t11.y,
          w00 * t00.z + w10 * t10.z + w01 * t01.z + w11 * t11.z, w00 * t00.w + w10 * t10.w + w01 * t01.w + w11 * t11.w};
}

}  // namespace

Vec4 sampleCube(const CubeImage& cube, Vec3 direction) {
  if (!std::isfinite(direction.x) || !std::isfinite(direction.y) || !std::isfinite(direction.z)) return {};
  if (direction.x == 0 && direction.y == 0 && direction.z == 0) return {};
  if (!isValidCube(cube)) return {};
  const int n = cube.faces[0].width;
  const CubeFaceCoord c = cubeFaceCoord(direction);
  const double x = c.s * n - 0.5, y = c.t * n - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const int i0 = static_cast<int>(fx), j0 = static_cast<int>(fy);
  return blend(cubeTexel(cube, c.face, i0, j0), cubeTexel(cube, c.face, i0 + 1, j0),
               cubeTexel(cube, c.face, i0, j0 + 1), cubeTexel(cube, c.face, i0 + 1, j0 + 1), x - fx, y - fy);
}

namespace {

// Wraps an integer texel coordinate (held in a double) by the address mode.
int wrapIndex(double i, int size, bool repeat) {
  if (repeat) {
    const double m = i - size * std::floor(i / size);
    return m >= 0 && m < size ? static_cast<int>(m) : 0;  // 0 only past 2^53, where the weights are 0/1 anyway
  }
  return static_cast<int>(std::clamp(i, 0.0, static_cast<double>(size - 1)));
}

}  // namespace

Vec4 sampleBilinear(const Image& image, double u, double v, bool repeat) {
  if (!std::isfinite(u) || !std::isfinite(v) || !isValidImage(image)) return {};
  const int w = image.width, h = image.height;
  double x = u * w - 0.5, y = v * h - 0.5;
  if (!repeat) {
    // Far outside, clamp-to-edge reads the edge texel with either weight.
    x = std::clamp(x, -1.0, static_cast<double>(w));
    y = std::clamp(y, -1.0, static_cast<double>(h));
  }
  const double fx = std::floor(x), fy = std::floor(y);
  const double a = x - fx, b = y - fy;
  const int i0 = wrapIndex(fx, w, repeat), i1 = wrapIndex(fx + 1, w, repeat);
  const int j0 = wrapIndex(fy, h, repeat), j1 = wrapIndex(fy + 1, h, repeat);
  return blend(image.at(i0, j0), image.at(i1, j0), image.at(i0, j1), image.at(i1, j1), a, b);
}

namespace {

// Nearest half-precision value (ties to even), as a float.
float roundToHalf(float value) {
  if (!std::isfinite(value) || value == 0) return value;
  int exponent = 0;
  std::frexp(value, &exponent);  // value = m·2^exponent, 0.5 ≤ |m| < 1
  // 11 significant bits for normal halves; the spacing stays 2^-24 below 2^-14.
  const int spacingExponent = std::max(exponent - 11, -24);
  const float spacing = std::ldexp(1.0f, spacingExponent);
  const float rounded = std::nearbyint(value / spacing) * spacing;
  return std::abs(rounded) > 65504.0f ? std::copysign(INFINITY, value) : rounded;
}

}  // namespace

Image withPrecision(Image image, TexelPrecision precision) {
  for (float& v : image.pixels) {
    if (precision == TexelPrecision::Float16) v = roundToHalf(v);
    if (precision == TexelPrecision::Unorm8) v = std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
  }
  return image;
}

}  // namespace prism::scene
