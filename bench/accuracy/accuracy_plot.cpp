#include "accuracy_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "prism/scene/image_drawing.h"
#include "prism/scene/png.h"

namespace {

using prism::scene::Image;
using prism::scene::Rgb;
using prism::scene::drawText;
using prism::scene::fillRect;

constexpr double kLogMin = -3, kLogMax = 2;  // 0.001 .. 100 steps
constexpr int kLegendWidth = 330;

// Okabe and Ito's colour-blind safe palette, without its yellow (unreadable on white).
Rgb palette(int i) {
  static const Rgb colours[] = {{0, 0, 0},         {0.9f, 0.6f, 0},     {0.34f, 0.71f, 0.91f}, {0, 0.62f, 0.45f},
                                {0, 0.45f, 0.7f},  {0.84f, 0.37f, 0},   {0.8f, 0.47f, 0.65f}};
  return colours[static_cast<size_t>(i) % (sizeof colours / sizeof colours[0])];
}

void marker(Image& image, int x, int y, MarkerShape shape, Rgb c, bool hollow) {
  const int r = 5;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      bool inside = false, edge = false;
      switch (shape) {
        case MarkerShape::Circle:
          inside = dx * dx + dy * dy <= r * r;
          edge = inside && dx * dx + dy * dy > (r - 2) * (r - 2);
          break;
        case MarkerShape::Square:
          inside = std::abs(dx) <= r - 1 && std::abs(dy) <= r - 1;
          edge = inside && (std::abs(dx) > r - 3 || std::abs(dy) > r - 3);
          break;
        case MarkerShape::Diamond:
          inside = std::abs(dx) + std::abs(dy) <= r + 1;
          edge = inside && std::abs(dx) + std::abs(dy) > r - 2;
          break;
        case MarkerShape::Triangle:  // pointing up
          inside = dy >= -r && dy <= r - 1 && 2 * std::abs(dx) <= dy + r;
          edge = inside && (dy > r - 3 || 2 * std::abs(dx) > dy + r - 4);
          break;
      }
      if (inside && (!hollow || edge)) fillRect(image, x + dx, y + dy, x + dx + 1, y + dy + 1, c);
    }
}

}  // namespace

int PlotLayout::x(double ratio) const { return left + static_cast<int>((right - left) * ratio / maxRatio); }

int PlotLayout::y(double steps) const {
  if (!(steps >= std::pow(10.0, kLogMin))) return floorBand;
  const double l = std::min(std::log10(steps), kLogMax);
  return bottom - static_cast<int>((bottom - top) * (l - kLogMin) / (kLogMax - kLogMin));
}

PlotLayout plotLayout(const std::vector<PlotPoint>& points) {
  PlotLayout l;
  // The medians set the range; a round far slower than the rest would squash
  // every point to the left, so its bar is cut at the edge with an arrow.
  for (const PlotPoint& p : points) l.maxRatio = std::max(l.maxRatio, p.timeRatio);
  l.maxRatio = std::ceil(l.maxRatio * 5 + 0.25) / 5;  // room for a label right of the last point
  l.legendLeft = l.width - kLegendWidth;
  l.right = l.legendLeft - 30;
  l.floorBand = l.bottom + 22;
  return l;
}

Image drawAccuracyPlot(const std::vector<PlotPoint>& points) {
  const PlotLayout l = plotLayout(points);
  Image image = prism::scene::solidImage(l.width, l.height, 1, 1, 1, 1);
  const Rgb black{0, 0, 0}, grid{0.88f, 0.88f, 0.88f}, band{0.95f, 0.95f, 0.95f};
  fillRect(image, l.left, l.bottom + 10, l.right, l.floorBand + 12, band);
  drawText(image, 4, l.floorBand - 6, "<0.001", black, 2);
  for (int e = -3; e <= 2; ++e) {
    const int y = l.y(std::pow(10, e));
    fillRect(image, l.left, y, l.right, y + 1, grid);
    drawText(image, 10, y - 6, e >= 0 ? std::to_string(static_cast<int>(std::pow(10, e))) : "1e" + std::to_string(e), black, 2);
  }
  const int axisBottom = l.floorBand + 12;
  const double step = l.maxRatio <= 2.6 ? 0.2 : l.maxRatio <= 6 ? 0.5 : 1;
  for (double r = 0; r <= l.maxRatio + 1e-9; r += step) {
    fillRect(image, l.x(r), l.top, l.x(r) + 1, axisBottom, grid);
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", r);
    drawText(image, l.x(r) - 10, axisBottom + 10, label, black, 2);
  }
  fillRect(image, l.left, l.top, l.left + 2, axisBottom, black);
  fillRect(image, l.left, axisBottom - 1, l.right, axisBottom + 1, black);
  drawText(image, l.left + 60, axisBottom + 40, "frame time / all pixel lights (same scene, same round; bar: min..max of rounds, arrow: beyond)",
           black, 2);
  drawText(image, 10, 10, "mean error vs ground truth, 8-bit output steps (log)", black, 2);

  // Error bars first, so markers stay on top.
  for (const PlotPoint& p : points) {
    if (!(p.ratioHigh > p.ratioLow)) continue;
    const bool cut = p.ratioHigh > l.maxRatio;
    const int y = l.y(p.meanSteps), x0 = l.x(p.ratioLow), x1 = l.x(std::min(p.ratioHigh, l.maxRatio));
    const Rgb c = palette(p.colour);
    fillRect(image, x0, y, x1 + 1, y + 1, c);
    fillRect(image, x0, y - 3, x0 + 1, y + 4, c);
    if (!cut) fillRect(image, x1, y - 3, x1 + 1, y + 4, c);
    for (int k = 0; cut && k < 4; ++k) fillRect(image, x1 - k, y - k, x1 - k + 1, y + k + 1, c);  // an arrowhead
  }
  for (const PlotPoint& p : points) {
    const int x = l.x(p.timeRatio), y = l.y(p.meanSteps);
    const bool belowFloor = !(p.meanSteps >= 1e-3);
    const Rgb c = palette(p.colour);
    marker(image, x, y, p.shape, c, belowFloor);
    if (belowFloor) {  // a down arrow: the value is somewhere below the axis
      fillRect(image, x, y + 6, x + 1, y + 11, c);
      fillRect(image, x - 2, y + 9, x + 3, y + 10, c);
    }
    const std::string n = std::to_string(p.lights);
    const int tx = x + 8 + prism::scene::textWidth(n) < l.right ? x + 8 : x - 8 - prism::scene::textWidth(n);
    drawText(image, tx, y - 3, n, c);
  }
  // The legend, in its own column.
  drawText(image, l.legendLeft, l.top, "configuration", black, 2);
  drawText(image, l.legendLeft, l.top + 18, "(number: lights; hollow", black, 2);
  drawText(image, l.legendLeft, l.top + 36, "with arrow: below 0.001)", black, 2);
  std::vector<const PlotPoint*> series;
  for (const PlotPoint& p : points)
    if (std::none_of(series.begin(), series.end(), [&](const PlotPoint* s) { return s->configuration == p.configuration; }))
      series.push_back(&p);
  for (size_t i = 0; i < series.size(); ++i) {
    const int y = l.top + 68 + static_cast<int>(i) * 26;
    marker(image, l.legendLeft + 6, y + 6, series[i]->shape, palette(series[i]->colour), false);
    drawText(image, l.legendLeft + 20, y - 1, series[i]->configuration, black, 2);
  }
  return image;
}

bool writeAccuracyPlot(const std::vector<PlotPoint>& points, const std::string& path, prism::DiagnosticList& diagnostics) {
  return prism::scene::writePng(drawAccuracyPlot(points), path, diagnostics);
}
