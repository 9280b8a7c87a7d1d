#include "accuracy_plot.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>

#include "prism/scene/image.h"
#include "prism/scene/png.h"

namespace {

using prism::scene::Image;

struct Rgb {
  float r, g, b;
};

void fill(Image& image, int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(y0, 0); y < std::min(y1, image.height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x) {
      float* p = image.texel(x, y);
      p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 1;
    }
}

// stb_easy_font emits quads of 4 vertices (x, y, z, colour) per glyph stroke; scale 2.
void text(Image& image, int x, int y, const std::string& s, Rgb c) {
  static char buffer[200000];
  char copy[256];
  std::snprintf(copy, sizeof copy, "%s", s.c_str());
  const int quads = stb_easy_font_print(0, 0, copy, nullptr, buffer, sizeof buffer);
  const float* v = reinterpret_cast<const float*>(buffer);
  for (int q = 0; q < quads; ++q) {
    const float* a = v + q * 16;  // 4 vertices × 4 floats (x, y, z, rgba bytes)
    fill(image, x + static_cast<int>(a[0] * 2), y + static_cast<int>(a[1] * 2), x + static_cast<int>(a[8] * 2),
         y + static_cast<int>(a[9] * 2), c);
  }
}

Rgb palette(size_t i) {
  static const Rgb colours[] = {{0.1f, 0.1f, 0.1f}, {0.85f, 0.1f, 0.1f}, {0.1f, 0.5f, 0.1f}, {0.1f, 0.2f, 0.85f},
                                {0.6f, 0.1f, 0.7f}, {0.95f, 0.55f, 0.0f}, {0.0f, 0.65f, 0.65f}, {0.55f, 0.35f, 0.1f},
                                {0.9f, 0.3f, 0.6f}, {0.4f, 0.4f, 0.4f}, {0.5f, 0.7f, 0.0f}, {0.2f, 0.6f, 1.0f},
                                {1.0f, 0.8f, 0.1f},   {0.55f, 0.0f, 0.25f}, {0.3f, 0.85f, 0.55f}};
  return colours[i % (sizeof colours / sizeof colours[0])];
}

}  // namespace

bool writeAccuracyPlot(const std::vector<PlotPoint>& points, const std::string& path, prism::DiagnosticList& diagnostics) {
  const int width = 1100, height = 700, left = 90, right = 760, top = 40, bottom = 620;
  Image image = prism::scene::solidImage(width, height, 1, 1, 1, 1);
  std::vector<std::string> names;
  double maxRatio = 1;
  for (const PlotPoint& p : points) {
    if (std::find(names.begin(), names.end(), p.configuration) == names.end()) names.push_back(p.configuration);
    maxRatio = std::max(maxRatio, p.timeRatio);
  }
  maxRatio = std::ceil(maxRatio * 5) / 5;
  const double logMin = -3, logMax = 2;  // 0.001 .. 100 steps
  const auto px = [&](double ratio) { return left + static_cast<int>((right - left) * ratio / maxRatio); };
  const auto py = [&](double steps) {
    const double l = std::clamp(std::log10(std::max(steps, 1e-3)), logMin, logMax);
    return bottom - static_cast<int>((bottom - top) * (l - logMin) / (logMax - logMin));
  };
  const Rgb black{0, 0, 0}, grid{0.88f, 0.88f, 0.88f};
  for (int e = -3; e <= 2; ++e) {
    fill(image, left, py(std::pow(10, e)), right, py(std::pow(10, e)) + 1, grid);
    text(image, 20, py(std::pow(10, e)) - 6, e >= 0 ? std::to_string(static_cast<int>(std::pow(10, e))) : "1e" + std::to_string(e), black);
  }
  for (double r = 0; r <= maxRatio + 1e-9; r += 0.2) {
    fill(image, px(r), top, px(r) + 1, bottom, grid);
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", r);
    text(image, px(r) - 10, bottom + 10, label, black);
  }
  fill(image, left, top, left + 2, bottom, black);
  fill(image, left, bottom - 1, right, bottom + 1, black);
  text(image, left + 120, bottom + 40, "frame time / all pixel lights (same scene, same run)", black);
  text(image, 10, 10, "mean error vs ground truth, 8-bit output steps (log)", black);
  for (const PlotPoint& p : points) {
    const size_t i = std::find(names.begin(), names.end(), p.configuration) - names.begin();
    const int x = px(p.timeRatio), y = py(p.meanSteps);
    fill(image, x - 4, y - 4, x + 5, y + 5, palette(i));
    text(image, x + 6, y - 6, std::to_string(p.lights), palette(i));
  }
  text(image, right + 20, top, "configuration (n = lights)", black);
  for (size_t i = 0; i < names.size(); ++i) {
    const int y = top + 30 + static_cast<int>(i) * 26;
    fill(image, right + 20, y, right + 32, y + 12, palette(i));
    text(image, right + 40, y - 2, names[i], black);
  }
  return prism::scene::writePng(image, path, diagnostics);
}
