#include "prism/reference/rasterizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace prism::reference {
namespace {

using scene::Vec4;

// A vertex of the clipped polygon: its clip position and its weights of the
// original triangle's vertices (clipping is linear in clip space).
struct ClipVertex {
  Vec4 position;
  std::array<double, 3> weights;
};

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t) {
  ClipVertex r;
  r.position = {a.position.x + (b.position.x - a.position.x) * t, a.position.y + (b.position.y - a.position.y) * t,
                a.position.z + (b.position.z - a.position.z) * t, a.position.w + (b.position.w - a.position.w) * t};
  for (int i = 0; i < 3; ++i) r.weights[i] = a.weights[i] + (b.weights[i] - a.weights[i]) * t;
  return r;
}

// Sutherland–Hodgman against one plane, `distance(v) >= 0` inside.
template <typename Distance>
std::vector<ClipVertex> clipAgainst(const std::vector<ClipVertex>& polygon, Distance distance) {
  std::vector<ClipVertex> out;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const ClipVertex& a = polygon[i];
    const ClipVertex& b = polygon[(i + 1) % polygon.size()];
    const double da = distance(a.position), db = distance(b.position);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(lerp(a, b, da / (da - db)));
  }
  return out;
}

double snap(double value, int bits) {
  if (bits <= 0) return value;
  const double scale = std::ldexp(1.0, bits);
  return std::round(value * scale) / scale;
}

struct ScreenVertex {
  double x, y, depth, inverseW;
  std::array<double, 3> weights;
};

void rasterizeScreenTriangle(const ScreenVertex (&v)[3], int width, int height, const RasterState& state,
                             const std::function<void(const Fragment&)>& emit) {
  // Vulkan's signed area; clockwise front faces have a < 0.
  double sum = 0;
  for (int i = 0; i < 3; ++i) sum += v[i].x * v[(i + 1) % 3].y - v[(i + 1) % 3].x * v[i].y;
  const double area = -0.5 * sum;
  if (area == 0) return;
  const bool front = state.frontFaceClockwise ? area < 0 : area > 0;
  if ((state.cull == CullMode::Back && !front) || (state.cull == CullMode::Front && front)) return;

  // Edge k runs from vertex k to k + 1 and is opposite vertex k + 2.
  const double twiceArea = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
  const double orientation = twiceArea > 0 ? 1 : -1;
  bool topLeft[3];
  for (int k = 0; k < 3; ++k) {
    const ScreenVertex& a = v[k];
    const ScreenVertex& b = v[(k + 1) % 3];
    const double inwardX = -(b.y - a.y) * orientation, inwardY = (b.x - a.x) * orientation;
    topLeft[k] = inwardX > 0 || (inwardX == 0 && inwardY > 0);  // left edge, or a horizontal top edge (y down)
  }
  const double minX = std::min({v[0].x, v[1].x, v[2].x}), maxX = std::max({v[0].x, v[1].x, v[2].x});
  const double minY = std::min({v[0].y, v[1].y, v[2].y}), maxY = std::max({v[0].y, v[1].y, v[2].y});
  const int x0 = std::max(0, static_cast<int>(std::floor(minX - 0.5)));
  const int x1 = std::min(width - 1, static_cast<int>(std::ceil(maxX - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::floor(minY - 0.5)));
  const int y1 = std::min(height - 1, static_cast<int>(std::ceil(maxY - 0.5)));

  // Edge k's function at (px, py): positive inside, by the area it spans with the point.
  auto edge = [&](int k, double px, double py) {
    const ScreenVertex& a = v[k];
    const ScreenVertex& b = v[(k + 1) % 3];
    return ((b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x)) * orientation;
  };
  // Screen-space barycentrics at (px, py): vertex i is weighted by the edge opposite it.
  auto barycentrics = [&](double px, double py, std::array<double, 3>& lambda) {
    const double e[3] = {edge(0, px, py), edge(1, px, py), edge(2, px, py)};
    const double total = e[0] + e[1] + e[2];
    lambda = {e[1] / total, e[2] / total, e[0] / total};
  };
  const bool offsetAttributes = state.attributeOffset[0] != 0 || state.attributeOffset[1] != 0;

  Fragment f;
  f.frontFacing = front;
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5;
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) {
        const double e = edge(k, px, py);
        inside = e > 0 || (e == 0 && topLeft[k]);
      }
      if (!inside) continue;
      std::array<double, 3> lambda;
      barycentrics(px, py, lambda);
      f.depth = lambda[0] * v[0].depth + lambda[1] * v[1].depth + lambda[2] * v[2].depth;
      // Attributes where state.attributeOffset moves the sample (coverage and depth stay the centre's).
      if (offsetAttributes) barycentrics(px + state.attributeOffset[0], py + state.attributeOffset[1], lambda);
      double perspective[3], norm = 0;
      for (int i = 0; i < 3; ++i) norm += perspective[i] = lambda[i] * v[i].inverseW;
      f.x = x;
      f.y = y;
      for (int j = 0; j < 3; ++j) {
        double w = 0;
        for (int i = 0; i < 3; ++i) w += perspective[i] / norm * v[i].weights[j];
        f.weights[j] = w;
      }
      emit(f);
    }
  }
}

}  // namespace

void rasterizeTriangle(const std::array<scene::Vec4, 3>& clip, int width, int height, const RasterState& state,
                       const std::function<void(const Fragment&)>& emit) {
  std::vector<ClipVertex> polygon = {{clip[0], {1, 0, 0}}, {clip[1], {0, 1, 0}}, {clip[2], {0, 0, 1}}};
  const bool inside = std::all_of(clip.begin(), clip.end(), [](const Vec4& p) { return p.z >= 0 && p.z <= p.w; });
  if (!inside) {
    polygon = clipAgainst(polygon, [](const Vec4& p) { return p.z; });
    polygon = clipAgainst(polygon, [](const Vec4& p) { return p.w - p.z; });
    if (polygon.size() < 3) return;
  }
  std::vector<ScreenVertex> screen;
  for (const ClipVertex& c : polygon) {
    const double inverseW = 1 / c.position.w;
    screen.push_back({snap((c.position.x * inverseW + 1) * 0.5 * width, state.subpixelBits),
                      snap((c.position.y * inverseW + 1) * 0.5 * height, state.subpixelBits), c.position.z * inverseW,
                      inverseW, c.weights});
  }
  // A convex polygon: a fan from its first vertex.
  for (size_t i = 1; i + 1 < screen.size(); ++i) {
    const ScreenVertex triangle[3] = {screen[0], screen[i], screen[i + 1]};
    rasterizeScreenTriangle(triangle, width, height, state, emit);
  }
}

}  // namespace prism::reference
