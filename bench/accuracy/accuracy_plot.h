#pragma once
// The error-against-cost plot of docs/ACCURACY.md, drawn into a PNG: frame
// time relative to all pixel lights on x, mean error in 8-bit output steps on
// a log scale on y, one colour per configuration (legend), each point labelled
// with its scene's light count.
#include <string>
#include <vector>

#include "prism/diagnostics/diagnostic.h"

struct PlotPoint {
  std::string configuration;
  int lights = 0;
  double timeRatio = 0;
  double meanSteps = 0;
};

bool writeAccuracyPlot(const std::vector<PlotPoint>& points, const std::string& path, prism::DiagnosticList& diagnostics);
