#pragma once
// The diff picture of a validation case (docs/VALIDATION.md, "The heat map"):
// each pixel's error on a perceptual scale (inferno: black, purple, red,
// orange, pale yellow) over five decades of the threshold, 0.001× to 100×
// on a log axis so that both a passing case's 0.01/255 and a failing case's
// 80/255 show structure; edge-masked pixels grey, non-finite ones cyan; the
// worst compared pixel ringed in green; and under it a scale bar with the
// threshold marked. Small images are enlarged (nearest) to 256 pixels wide
// first so that the scale's text can be read.

#include "prism/reference/reference_comparison.h"
#include "prism/scene/image.h"
#include "prism/scene/image_drawing.h"

namespace prism::validation {

// The colour of an error of `steps` (1/255) against `thresholdSteps` (0 reads as 1).
scene::Rgb heatColour(double steps, double thresholdSteps);

scene::Image heatMap(const reference::ReferenceComparison& comparison, double thresholdSteps);

}  // namespace prism::validation
