#include "prism/scene/image_drawing.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <vector>

namespace prism::scene {

void fillRect(Image& image, int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(y0, 0); y < std::min(y1, image.height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x) {
      float* p = image.texel(x, y);
      p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 1;
    }
}

void outlineRect(Image& image, int x0, int y0, int x1, int y1, int t, Rgb c) {
  fillRect(image, x0, y0, x1, y0 + t, c);
  fillRect(image, x0, y1 - t, x1, y1, c);
  fillRect(image, x0, y0, x0 + t, y1, c);
  fillRect(image, x1 - t, y0, x1, y1, c);
}

// stb_easy_font emits one quad (4 vertices of x, y, z, rgba bytes) per stroke.
void drawText(Image& image, int x, int y, const std::string& text, Rgb c, int scale) {
  std::string copy = text.substr(0, 255);
  std::vector<char> buffer(copy.size() * 1024 + 1024);  // up to 16 strokes of 64 bytes per character
  const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
  const float* v = reinterpret_cast<const float*>(buffer.data());
  for (int q = 0; q < quads; ++q) {
    const float* a = v + q * 16;
    fillRect(image, x + static_cast<int>(a[0] * scale), y + static_cast<int>(a[1] * scale),
             x + static_cast<int>(a[8] * scale), y + static_cast<int>(a[9] * scale), c);
  }
}

int textWidth(const std::string& text, int scale) {
  std::string copy = text.substr(0, 255);
  return stb_easy_font_width(copy.data()) * scale;
}

}  // namespace prism::scene
