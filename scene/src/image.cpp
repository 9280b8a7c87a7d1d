#include "prism/scene/image.h"

#include <cstring>

namespace prism::scene {

using scene::Vec3;
using scene::Vec4;

bool isValidImage(const Image& image) {
  return image.width > 0 && image.height > 0 && image.channels == 4 &&
         image.pixels.size() == static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4;
}

Image blankImage(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.pixels.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0.0f);
  return image;
}

Image solidImage(int width, int height, double r, double g, double b, double a) {
  Image image = blankImage(std::max(width, 0), std::max(height, 0));
  const float v[4] = {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b), static_cast<float>(a)};
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = v[i % 4];
  return image;
}

Image flipRows(const Image& image) {
  Image out = image;
  const size_t row = static_cast<size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    std::memcpy(&out.pixels[static_cast<size_t>(y) * row],
                &image.pixels[static_cast<size_t>(image.height - 1 - y) * row], row * sizeof(float));
  return out;
}

}  // namespace prism::scene
