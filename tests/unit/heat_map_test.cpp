// The validation heat map (validation/heat_map.h): a perceptual scale whose
// brightness grows with the error, normalised to the threshold, the worst
// pixel ringed, a scale bar under the map.

#include <gtest/gtest.h>

#include <cmath>

#include "prism/validation/heat_map.h"

namespace prism::validation {
namespace {

double luminance(scene::Rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

TEST(HeatMap, BrightnessGrowsWithTheErrorOverFiveDecadesOfTheThreshold) {
  EXPECT_LT(luminance(heatColour(0, 1)), 0.01);  // no error: black
  double previous = -1;
  for (double steps = 0.001; steps <= 100.01; steps *= std::sqrt(10.0)) {
    const double l = luminance(heatColour(steps, 1));
    EXPECT_GT(l, previous) << steps;
    previous = l;
  }
  EXPECT_GT(luminance(heatColour(100, 1)), 0.9);  // 100× the threshold: near white
  // Normalised to the threshold: the same share of it gives the same colour.
  const scene::Rgb a = heatColour(0.5, 1), b = heatColour(1.5, 3);
  EXPECT_NEAR(a.r, b.r, 1e-6);
  EXPECT_NEAR(a.g, b.g, 1e-6);
  EXPECT_NEAR(a.b, b.b, 1e-6);
  // A passing case's typical 0.1/255 is visibly apart from exact equality and from the threshold.
  EXPECT_GT(luminance(heatColour(0.1, 1)) - luminance(heatColour(0, 1)), 0.05);
  EXPECT_GT(luminance(heatColour(1, 1)) - luminance(heatColour(0.1, 1)), 0.1);
}

TEST(HeatMap, RingsTheWorstPixelAndAddsAScaleBar) {
  reference::ReferenceComparison c;
  c.width = c.height = 32;
  c.errorSteps.assign(32 * 32, 0.01f);
  c.masked.assign(32 * 32, 0);
  c.errorSteps[10 * 32 + 20] = 7;
  c.metrics.worstX = 20;
  c.metrics.worstY = 10;
  c.metrics.maxSteps = 7;
  const scene::Image map = heatMap(c, 1);
  const int zoom = 8;  // 32 → 256 pixels wide
  ASSERT_EQ(map.width, 256);
  EXPECT_GT(map.height, 256 + 40);  // the scale bar and its labels
  // The worst pixel keeps its colour; the ring around it is green.
  const float* worst = map.texel(20 * zoom + 4, 10 * zoom + 4);
  const scene::Rgb expected = heatColour(7, 1);
  EXPECT_NEAR(worst[0], expected.r, 1e-6);
  const float* ring = map.texel(20 * zoom + 4 - (4 + zoom), 10 * zoom + 4);
  EXPECT_GT(ring[1], 0.9f);
  EXPECT_LT(ring[0], 0.2f);
  // The bar runs from the scale's bottom (left) to its top (right).
  const int barY = 256 + 6 + 7;
  EXPECT_LT(luminance({map.texel(14, barY)[0], map.texel(14, barY)[1], map.texel(14, barY)[2]}), 0.01);
  const float* top = map.texel(256 - 28, barY);  // the bar ends 26 pixels before the edge
  EXPECT_GT(luminance({top[0], top[1], top[2]}), 0.9);
}

}  // namespace
}  // namespace prism::validation
