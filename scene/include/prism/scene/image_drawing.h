#pragma once
// Drawing into an Image for pictures people read (heat maps with their scale,
// benchmark plots): filled rectangles, outlines and text in stb_easy_font's
// strokes. Coordinates are pixels, x right, y down; what falls outside the
// image is clipped.

#include <string>

#include "prism/scene/image.h"

namespace prism::scene {

struct Rgb {
  float r = 0, g = 0, b = 0;
};

// Fills [x0, x1) × [y0, y1).
void fillRect(Image& image, int x0, int y0, int x1, int y1, Rgb colour);
// A `thickness`-pixel frame inside [x0, x1) × [y0, y1).
void outlineRect(Image& image, int x0, int y0, int x1, int y1, int thickness, Rgb colour);
// Text with its top-left at (x, y), each font unit `scale` pixels (a glyph is about 6 × 7 units).
void drawText(Image& image, int x, int y, const std::string& text, Rgb colour, int scale = 1);
int textWidth(const std::string& text, int scale = 1);

}  // namespace prism::scene
