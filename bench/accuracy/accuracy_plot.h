#pragma once
// The error-against-cost plot of docs/ACCURACY.md, drawn into a PNG: frame
// time relative to all pixel lights on x, with a bar from the smallest to the
// largest ratio of the repeated rounds (cut with an arrow past the medians'
// range); mean error in 8-bit output steps on a
// log scale on y, values below the axis floor (0.001) in a band under it
// with a down arrow. Each configuration has its own marker (shape and colour,
// colour-blind safe), named in a legend beside the axes; each point is
// labelled with its scene's light count.
#include <string>
#include <vector>

#include "prism/diagnostics/diagnostic.h"
#include "prism/scene/image.h"

enum class MarkerShape { Circle, Square, Diamond, Triangle };

struct PlotPoint {
  std::string configuration;
  MarkerShape shape = MarkerShape::Circle;
  int colour = 0;  // index into the plot's palette
  int lights = 0;
  double timeRatio = 0;                 // the median over all rounds' frames
  double ratioLow = 0, ratioHigh = 0;   // the rounds' smallest and largest ratio
  double meanSteps = 0;
};

// Where things are, for drawing and for tests.
struct PlotLayout {
  int width = 1180, height = 720;
  int left = 90, right = 0, top = 40, bottom = 600;  // the axes box; right from the points
  int floorBand = 0;       // y of the band for values below the floor
  int legendLeft = 0;      // the legend's column starts here, right of the axes
  double maxRatio = 1;
  int x(double ratio) const;
  int y(double meanSteps) const;  // in the band below the floor for values under 0.001
};

PlotLayout plotLayout(const std::vector<PlotPoint>& points);
prism::scene::Image drawAccuracyPlot(const std::vector<PlotPoint>& points);
bool writeAccuracyPlot(const std::vector<PlotPoint>& points, const std::string& path, prism::DiagnosticList& diagnostics);
