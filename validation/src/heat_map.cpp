#include "prism/validation/heat_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace prism::validation {
namespace {

constexpr double kDecadesBelow = 3, kDecadesAbove = 2;  // 0.001× .. 100× the threshold
const scene::Rgb kMasked{0.5f, 0.5f, 0.5f}, kNonFinite{0, 1, 1}, kWorst{0.1f, 1, 0.2f}, kText{1, 1, 1};

// matplotlib's inferno (CC0), as a degree-6 polynomial fit per channel
// (CC0), t in [0, 1].
scene::Rgb inferno(double t) {
  static const double c[7][3] = {{0.0002189403691192265, 0.001651004631001012, -0.01948089843709184},
                                 {0.1065134194856116, 0.5639564367884091, 3.932712388889277},
                                 {11.60249308247187, -3.972853965665698, -15.9423941062914},
                                 {-41.70399613139459, 17.43639888205313, 44.35414519872813},
                                 {77.162935699427, -33.40235894210092, -81.80730925738993},
                                 {-71.31942824499214, 32.62606426397723, 73.20951985803202},
                                 {25.13112622477341, -12.24266895238567, -23.07032500287172}};
  double rgb[3];
  for (int k = 0; k < 3; ++k) {
    double v = c[6][k];
    for (int i = 5; i >= 0; --i) v = v * t + c[i][k];
    rgb[k] = std::clamp(v, 0.0, 1.0);
  }
  return {static_cast<float>(rgb[0]), static_cast<float>(rgb[1]), static_cast<float>(rgb[2])};
}

// Where an error sits on the scale: 0 at (or below) 0.001× the threshold, 1 at (or above) 100×.
double scalePosition(double steps, double threshold) {
  if (!(steps > 0)) return 0;
  const double decades = std::log10(steps / threshold);
  return std::clamp((decades + kDecadesBelow) / (kDecadesBelow + kDecadesAbove), 0.0, 1.0);
}

double unit(double thresholdSteps) { return thresholdSteps > 0 ? thresholdSteps : 1; }

std::string label(double steps) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", steps);
  return text;
}

}  // namespace

scene::Rgb heatColour(double steps, double thresholdSteps) { return inferno(scalePosition(steps, unit(thresholdSteps))); }

scene::Image heatMap(const reference::ReferenceComparison& comparison, double thresholdSteps) {
  const double threshold = unit(thresholdSteps);
  const int w = std::max(comparison.width, 1), h = std::max(comparison.height, 1);
  const int zoom = std::max(1, (256 + w - 1) / w);
  const int barTop = h * zoom + 6, barHeight = 14, height = barTop + barHeight + 44;
  const int width = std::max(w * zoom, 256);
  scene::Image out = scene::solidImage(width, height, 0.12f, 0.12f, 0.12f, 1);

  for (size_t i = 0; i < comparison.errorSteps.size(); ++i) {
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    const float e = comparison.errorSteps[i];
    const scene::Rgb colour = std::isnan(e) ? kNonFinite : comparison.masked[i] ? kMasked : inferno(scalePosition(e, threshold));
    scene::fillRect(out, x * zoom, y * zoom, (x + 1) * zoom, (y + 1) * zoom, colour);
  }
  // The worst compared pixel, ringed so a single bad pixel is found at a glance.
  const reference::ComparisonMetrics& m = comparison.metrics;
  if (m.worstX >= 0 && m.maxSteps > 0) {
    const int cx = m.worstX * zoom + zoom / 2, cy = m.worstY * zoom + zoom / 2, r = 4 + zoom;
    scene::outlineRect(out, cx - r, cy - r, cx + r + 1, cy + r + 1, 2, kWorst);
  }

  // The scale bar: left edge 0.001× the threshold, right edge 100×, a tick per decade.
  const int left = 12, right = width - 26;
  for (int x = left; x < right; ++x)
    scene::fillRect(out, x, barTop, x + 1, barTop + barHeight, inferno(double(x - left) / (right - left - 1)));
  for (int d = 0; d <= kDecadesBelow + kDecadesAbove; ++d) {
    const int x = left + static_cast<int>(std::lround(double(right - left - 1) * d / (kDecadesBelow + kDecadesAbove)));
    const bool atThreshold = d == kDecadesBelow;
    scene::fillRect(out, x - (atThreshold ? 1 : 0), barTop - (atThreshold ? 4 : 0), x + 1 + (atThreshold ? 1 : 0),
                    barTop + barHeight + 3, atThreshold ? kWorst : kText);
    const std::string text = label(threshold * std::pow(10.0, d - kDecadesBelow));
    const int tx = std::clamp(x - scene::textWidth(text) / 2, 0, width - scene::textWidth(text));
    scene::drawText(out, tx, barTop + barHeight + 5, text, atThreshold ? kWorst : kText);
  }
  const int legend = barTop + barHeight + 18;
  scene::drawText(out, left, legend, "error /255 (log); green tick: threshold " + label(thresholdSteps), kText);
  scene::fillRect(out, left, legend + 13, left + 8, legend + 21, kMasked);
  scene::drawText(out, left + 11, legend + 13, "edge, not compared", kText);
  scene::fillRect(out, left + 120, legend + 13, left + 128, legend + 21, kNonFinite);
  scene::drawText(out, left + 131, legend + 13, "NaN/Inf", kText);
  scene::outlineRect(out, left + 180, legend + 12, left + 190, legend + 22, 2, kWorst);
  scene::drawText(out, left + 193, legend + 13, "worst", kText);
  return out;
}

}  // namespace prism::validation
