#include "prism/reference/reference_comparison.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "prism/scene/color_space.h"

namespace prism::reference {
namespace {

double toLinearLight(double value, scene::ColorSpace space) {
  return space == scene::ColorSpace::Gamma ? scene::srgbToLinear(value) : value;
}

}  // namespace

double outputValue(double v, scene::ColorSpace space) {
  const double clamped = std::clamp(std::isnan(v) ? 0.0 : v, 0.0, 1.0);
  return space == scene::ColorSpace::Linear ? scene::linearToSrgb(clamped) : clamped;
}

ReferenceComparison compareWithReference(const scene::Image& gpu, const ReferenceImage& reference,
                                         const ComparisonOptions& options) {
  ReferenceComparison r;
  ComparisonMetrics& m = r.metrics;
  m.sameSize = scene::isValidImage(gpu) && gpu.width == reference.width && gpu.height == reference.height;
  if (!m.sameSize) return r;
  r.width = gpu.width;
  r.height = gpu.height;
  m.pixels = static_cast<size_t>(gpu.width) * gpu.height;
  r.masked = options.maskEdges ? edgeMask(reference.coverage) : std::vector<uint8_t>(m.pixels, 0);
  r.errorSteps.assign(m.pixels, 0);
  double sumLinear = 0, sumSteps = 0, sumSquares = 0, worstExcess = 0;
  const scene::ColorSpace space = reference.colorSpace;
  for (size_t i = 0; i < m.pixels; ++i) {
    const float* g = &gpu.pixels[i * 4];
    const scene::Vec3 ref = reference.color[i];
    const double expected[3] = {ref.x, ref.y, ref.z};
    if (!std::isfinite(g[0]) || !std::isfinite(g[1]) || !std::isfinite(g[2])) {
      ++m.nonFinite;
      r.errorSteps[i] = std::numeric_limits<float>::quiet_NaN();
      continue;
    }
    double worst = 0;
    for (int c = 0; c < 3; ++c) {
      const double steps = std::abs(outputValue(g[c], space) - outputValue(expected[c], space)) * 255;
      worst = std::max(worst, steps);
      if (r.masked[i]) continue;
      const double linear = std::abs(toLinearLight(g[c], space) - toLinearLight(expected[c], space));
      m.maxLinear = std::max(m.maxLinear, linear);
      sumLinear += linear;
      sumSteps += steps;
      sumSquares += (steps / 255) * (steps / 255);
    }
    r.errorSteps[i] = static_cast<float>(worst);
    if (r.masked[i]) continue;
    ++m.compared;
    if (reference.coverage.object[i] >= 0) ++m.covered;
    if (worst > options.thresholdSteps) {
      const double allowed = options.thresholdSteps + (options.allowance ? (*options.allowance)[i] : 0);
      if (worst <= allowed) {
        ++m.withinAllowance;
      } else {
        ++m.overThreshold;
        if (m.worstOverX < 0 || worst - allowed > worstExcess) {
          worstExcess = worst - allowed;
          m.worstOverSteps = worst;
          m.worstOverX = static_cast<int>(i % gpu.width);
          m.worstOverY = static_cast<int>(i / gpu.width);
        }
      }
    }
    if (worst > m.maxSteps || m.worstX < 0) {
      m.maxSteps = worst;
      m.worstX = static_cast<int>(i % gpu.width);
      m.worstY = static_cast<int>(i / gpu.width);
    }
  }
  const double channels = 3.0 * m.compared;
  if (m.compared) {
    m.meanLinear = sumLinear / channels;
    m.meanSteps = sumSteps / channels;
  }
  const double mse = m.compared ? sumSquares / channels : 0;
  m.psnr = mse > 0 ? 10 * std::log10(1 / mse) : std::numeric_limits<double>::infinity();
  return r;
}

scene::Image displayImage(const scene::Image& target, scene::ColorSpace space) {
  scene::Image out = target;
  for (size_t i = 0; i < out.pixels.size(); ++i)
    out.pixels[i] = i % 4 == 3 ? 1.0f : static_cast<float>(outputValue(out.pixels[i], space));
  return out;
}

scene::Image asTargetImage(const ReferenceImage& reference) {
  scene::Image out = scene::solidImage(reference.width, reference.height, 0, 0, 0, 1);
  for (size_t i = 0; i < reference.color.size(); ++i) {
    out.pixels[i * 4] = static_cast<float>(reference.color[i].x);
    out.pixels[i * 4 + 1] = static_cast<float>(reference.color[i].y);
    out.pixels[i * 4 + 2] = static_cast<float>(reference.color[i].z);
  }
  return out;
}

scene::Image displayImage(const ReferenceImage& reference) { return displayImage(asTargetImage(reference), reference.colorSpace); }

}  // namespace prism::reference
