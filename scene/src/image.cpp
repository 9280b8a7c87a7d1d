#include "prism/scene/image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "prism/io/atomic_file.h"

namespace prism::scene {

using scene::Vec3;
using scene::Vec4;

bool isValidImage(const Image& image) {
  return image.width > 0 && image.height > 0 && image.channels == 4 &&
         image.pixels.size() == static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4;
}

namespace {

bool readFile(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return false;
  out = text.str();
  return true;
}

Image blankImage(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.pixels.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0.0f);
  return image;
}

}  // namespace

std::optional<Image> loadPng(const std::string& path, DiagnosticList& diagnostics) {
  const SourceLocation at{path, 0, 0};
  std::string bytes;
  if (!readFile(path, bytes)) {
    diagnostics.error(at, "cannot open file");
    return std::nullopt;
  }
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) {
    diagnostics.error(at, "not a PNG file");
    return std::nullopt;
  }
  if (bytes.size() > static_cast<size_t>(INT_MAX)) {
    diagnostics.error(at, "file too large");
    return std::nullopt;
  }
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int length = static_cast<int>(bytes.size());
  int width = 0, height = 0, components = 0;
  const bool sixteen = stbi_is_16_bit_from_memory(data, length) != 0;
  void* decoded = sixteen ? static_cast<void*>(stbi_load_16_from_memory(data, length, &width, &height, &components, 4))
                          : static_cast<void*>(stbi_load_from_memory(data, length, &width, &height, &components, 4));
  if (!decoded) {
    const char* reason = stbi_failure_reason();
    diagnostics.error(at, std::string("cannot decode PNG: ") + (reason ? reason : "unknown error"));
    return std::nullopt;
  }
  Image image = blankImage(width, height);
  const size_t count = image.pixels.size();
  if (sixteen) {
    const auto* p = static_cast<const stbi_us*>(decoded);
    for (size_t i = 0; i < count; ++i) image.pixels[i] = static_cast<float>(p[i] / 65535.0);
  } else {
    const auto* p = static_cast<const stbi_uc*>(decoded);
    for (size_t i = 0; i < count; ++i) image.pixels[i] = static_cast<float>(p[i] / 255.0);
  }
  stbi_image_free(decoded);
  return image;
}

namespace {

void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
}

unsigned char toByte(float value) {
  if (!(value > 0)) return 0;  // also NaN
  if (value >= 1) return 255;
  return static_cast<unsigned char>(std::lround(static_cast<double>(value) * 255.0));
}

}  // namespace

bool writePng(const Image& image, const std::string& path, DiagnosticList& diagnostics) {
  const SourceLocation at{path, 0, 0};
  if (!isValidImage(image)) {
    diagnostics.error(at, "cannot write PNG: invalid image (" + std::to_string(image.width) + "x" +
                              std::to_string(image.height) + ", " + std::to_string(image.channels) + " channels, " +
                              std::to_string(image.pixels.size()) + " values)");
    return false;
  }
  std::vector<unsigned char> bytes(image.pixels.size());
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = toByte(image.pixels[i]);
  std::string png;
  if (!stbi_write_png_to_func(appendBytes, &png, image.width, image.height, 4, bytes.data(), image.width * 4)) {
    diagnostics.error(at, "cannot encode PNG");
    return false;
  }
  std::string error;
  if (!writeFileAtomically(path, png, error)) {
    diagnostics.error(at, error.empty() ? "cannot write file" : error);
    return false;
  }
  return true;
}

Image solidImage(int width, int height, double r, double g, double b, double a) {
  Image image = blankImage(std::max(width, 0), std::max(height, 0));
  const float v[4] = {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b), static_cast<float>(a)};
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = v[i % 4];
  return image;
}

Image flipRows(const Image& image) {
  Image out = image;
  const size_t row = static_cast<size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    std::memcpy(&out.pixels[static_cast<size_t>(y) * row],
                &image.pixels[static_cast<size_t>(image.height - 1 - y) * row], row * sizeof(float));
  return out;
}

std::optional<Image> defaultTexture(const std::string& name) {
  const double half = 128.0 / 255.0;
  if (name == "white") return solidImage(4, 4, 1, 1, 1, 1);
  if (name == "black") return solidImage(4, 4, 0, 0, 0, 0);
  if (name == "red") return solidImage(4, 4, 1, 0, 0, 0);
  if (name == "gray" || name.empty()) return solidImage(4, 4, half, half, half, half);
  if (name == "bump") return solidImage(4, 4, half, half, 1, half);
  return std::nullopt;
}

double falloff(double t) {
  if (t >= 1) return 0;
  const double base = 1 / (1 + 25 * std::max(t, 0.0));
  return t <= 0.64 ? base : base * (1 - t) / 0.36;
}

Image falloffTable(int size) {
  Image image = blankImage(std::max(size, 1), 1);
  for (int i = 0; i < image.width; ++i) {
    float* p = image.texel(i, 0);
    p[0] = i < image.width - 1 ? static_cast<float>(falloff((i + 0.5) / image.width)) : 0.0f;
    p[1] = 0;
    p[2] = 0;
    p[3] = 1;
  }
  return image;
}

double defaultSpotCookieAlpha(double radius, int size) {
  const double r0 = 0.5 - std::sqrt(2.0) / size, r1 = r0 / 2;
  if (r0 <= 0 || radius >= r0) return 0;
  if (radius <= r1) return 1;
  const double x = (radius - r1) / (r0 - r1);
  return 1 - x * x * (3 - 2 * x);
}

Image defaultSpotCookie(int size) {
  Image image = blankImage(std::max(size, 1), std::max(size, 1));
  for (int j = 0; j < image.height; ++j)
    for (int i = 0; i < image.width; ++i) {
      const double du = (i + 0.5) / image.width - 0.5, dv = (j + 0.5) / image.height - 0.5;
      const float a = static_cast<float>(defaultSpotCookieAlpha(std::sqrt(du * du + dv * dv), image.width));
      float* p = image.texel(i, j);
      p[0] = p[1] = p[2] = p[3] = a;
    }
  return image;
}

// ---------------------------------------------------------------------------
// Cube maps

namespace {

const char* const kFaceNames[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

bool isValidCube(const CubeImage& cube) {
  const int n = cube.faces[0].width;
  for (const Image& face : cube.faces)
    if (!isValidImage(face) || face.width != n || face.height != n) return false;
  return true;
}

}  // namespace

std::optional<CubeImage> loadCubeFaces(const std::array<std::string, 6>& paths, DiagnosticList& diagnostics) {
  CubeImage cube;
  bool ok = true;
  for (int f = 0; f < 6; ++f) {
    std::optional<Image> image = loadPng(paths[static_cast<size_t>(f)], diagnostics);
    if (!image) {
      ok = false;
      continue;
    }
    cube.faces[static_cast<size_t>(f)] = std::move(*image);
  }
  if (!ok) return std::nullopt;
  const Image& first = cube.faces[0];
  for (int f = 0; f < 6; ++f) {
    const Image& face = cube.faces[static_cast<size_t>(f)];
    const std::string size = std::to_string(face.width) + "x" + std::to_string(face.height);
    if (face.width != face.height) {
      diagnostics.error({paths[static_cast<size_t>(f)], 0, 0},
                        std::string("cube face ") + kFaceNames[f] + " must be square, is " + size);
      ok = false;
    } else if (face.width != first.width) {
      diagnostics.error({paths[static_cast<size_t>(f)], 0, 0},
                        std::string("cube face ") + kFaceNames[f] + " is " + size + ", face +X is " +
                            std::to_string(first.width) + "x" + std::to_string(first.height));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return cube;
}

std::optional<CubeImage> cubeFromCross(const Image& cross, DiagnosticList& diagnostics, const std::string& sourceName) {
  const SourceLocation at{sourceName, 0, 0};
  if (!isValidImage(cross)) {
    diagnostics.error(at, "invalid image");
    return std::nullopt;
  }
  if (cross.width % 4 != 0 || cross.height % 3 != 0 || cross.width / 4 != cross.height / 3) {
    diagnostics.error(at, "a horizontal-cross cube map must be 4N x 3N pixels, is " + std::to_string(cross.width) +
                              "x" + std::to_string(cross.height));
    return std::nullopt;
  }
  const int n = cross.width / 4;
  // Cell (column, row) of each layer in the cross.
  static const int kCell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  CubeImage cube;
  for (int f = 0; f < 6; ++f) {
    Image face = blankImage(n, n);
    const int x0 = kCell[f][0] * n, y0 = kCell[f][1] * n;
    for (int y = 0; y < n; ++y)
      std::memcpy(face.texel(0, y), cross.texel(x0, y0 + y), static_cast<size_t>(n) * 4 * sizeof(float));
    cube.faces[static_cast<size_t>(f)] = std::move(face);
  }
  return cube;
}

std::optional<CubeImage> loadCubeCross(const std::string& path, DiagnosticList& diagnostics) {
  std::optional<Image> image = loadPng(path, diagnostics);
  if (!image) return std::nullopt;
  return cubeFromCross(*image, diagnostics, path);
}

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
