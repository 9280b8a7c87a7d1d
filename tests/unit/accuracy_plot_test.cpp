// The accuracy plot (bench/accuracy/accuracy_plot.h): the legend beside the
// axes, never over a point; values below the axis floor in their own band;
// a bar for the rounds' spread.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "accuracy/accuracy_plot.h"
#include "prism/scene/png.h"

namespace {

std::vector<PlotPoint> samplePoints() {
  return {{"all pixel", MarkerShape::Circle, 0, 16, 1.0, 1.0, 1.0, 0.0003},
          {"pixel 4", MarkerShape::Circle, 1, 16, 0.4, 0.37, 0.43, 1.28},
          {"all pixel, falloff 64 16f", MarkerShape::Diamond, 1, 16, 2.12, 1.82, 2.3, 0.0052},
          {"all pixel, half", MarkerShape::Triangle, 0, 1, 0.89, 0.8, 0.98, 0.0017}};
}

bool isWhite(const prism::scene::Image& image, int x, int y) {
  const float* p = image.texel(x, y);
  return p[0] == 1 && p[1] == 1 && p[2] == 1;
}

TEST(AccuracyPlot, TheLegendIsBesideTheAxesAndEveryBarFitsInThem) {
  const std::vector<PlotPoint> points = samplePoints();
  const PlotLayout l = plotLayout(points);
  EXPECT_LT(l.right, l.legendLeft);
  for (const PlotPoint& p : points) {
    EXPECT_LE(l.x(std::min(p.ratioHigh, l.maxRatio)), l.right) << p.configuration;
    EXPECT_LT(l.x(p.timeRatio) + 20, l.right) << p.configuration;  // the point and its label
    EXPECT_GT(l.x(p.ratioLow), l.left) << p.configuration;
  }
  const prism::scene::Image image = drawAccuracyPlot(points);
  // The bar of the slowest point: drawn from its low to its high ratio.
  const PlotPoint& slow = points[2];
  const int y = l.y(slow.meanSteps);
  EXPECT_FALSE(isWhite(image, l.x(slow.ratioLow) + 1, y));
  EXPECT_FALSE(isWhite(image, l.x(std::min(slow.ratioHigh, l.maxRatio)) - 1, y));
  if (const char* dir = std::getenv("PRISM_PLOT_OUT")) {  // to look at it
    prism::DiagnosticList d;
    prism::scene::writePng(image, std::string(dir) + "/accuracy-plot-test.png", d);
  }
}

TEST(AccuracyPlot, ValuesBelowTheFloorGoToTheBandUnderIt) {
  const std::vector<PlotPoint> points = samplePoints();
  const PlotLayout l = plotLayout(points);
  EXPECT_EQ(l.y(0.0003), l.floorBand);
  EXPECT_EQ(l.y(0), l.floorBand);
  EXPECT_GT(l.floorBand, l.y(0.001));  // under the floor's grid line
  EXPECT_LT(l.y(0.0017), l.y(0.001));
  // A hollow marker there: its centre is not painted, its rim is.
  const prism::scene::Image image = drawAccuracyPlot(points);
  const int x = l.x(1.0);
  EXPECT_FALSE(isWhite(image, x - 4, l.floorBand) && isWhite(image, x + 4, l.floorBand));
  const float* centre = image.texel(x, l.floorBand);
  EXPECT_GT(centre[0], 0.5f);  // the band (or a grid line), not the black marker
}

}  // namespace
