// A float image in memory: linear sRGB radiance-derived colour (cd m^-2) with an
// alpha that is 1 where the pixel has a view ray (the sky, or a scene point seen
// through the air) and 0 where the camera has none (outside a fisheye's circle).
// Rows run top to bottom.
#pragma once

#include <glm/vec4.hpp>
#include <vector>

namespace atmosphere {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<glm::vec4> pixels;  // width * height, row-major from the top

  Image() = default;
  // w x h pixels (each >= 0), all (0, 0, 0, 0).
  Image(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h) {}
  // Pixel (x, y), 0 <= x < width, 0 <= y < height from the top-left; not
  // bounds-checked (it is in the inner loops).
  glm::vec4& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
  const glm::vec4& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

}  // namespace atmosphere
