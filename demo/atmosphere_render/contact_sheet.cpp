#include "contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace atmosphere_render {
namespace {

constexpr std::uint8_t kBackground = 40;
constexpr std::uint8_t kText = 235;

int text_width(const std::string& text) {
  std::string copy = text;
  return stb_easy_font_width(copy.data());
}

// `text` cut to at most `width` pixels: its start replaced by "..", since a
// label's end (the value) says most.
std::string fit(const std::string& text, int width) {
  if (text_width(text) <= width) return text;
  std::string cut = text;
  while (!cut.empty() && text_width(".." + cut) > width) cut.erase(0, 1);
  return ".." + cut;
}

// Fills the font's quads (axis-aligned rectangles) into the sheet.
void draw_text(atmosphere::Srgb8Image& sheet, int x0, int y0, const std::string& text) {
  std::string copy = text;
  std::vector<char> buffer(300 * (copy.size() + 1));
  const int quads = stb_easy_font_print(static_cast<float>(x0), static_cast<float>(y0), copy.data(),
                                        nullptr, buffer.data(), static_cast<int>(buffer.size()));
  // Each vertex: x, y, z (floats) and a colour (4 bytes); 4 vertices a quad.
  for (int q = 0; q < quads; ++q) {
    float min_x = 1e9f, min_y = 1e9f, max_x = -1e9f, max_y = -1e9f;
    for (int v = 0; v < 4; ++v) {
      float xy[2];
      std::memcpy(xy, buffer.data() + (q * 4 + v) * 16, sizeof xy);
      min_x = std::min(min_x, xy[0]);
      max_x = std::max(max_x, xy[0]);
      min_y = std::min(min_y, xy[1]);
      max_y = std::max(max_y, xy[1]);
    }
    for (int y = static_cast<int>(std::lround(min_y)); y < static_cast<int>(std::lround(max_y));
         ++y) {
      for (int x = static_cast<int>(std::lround(min_x)); x < static_cast<int>(std::lround(max_x));
           ++x) {
        if (x < 0 || y < 0 || x >= sheet.width || y >= sheet.height) continue;
        std::uint8_t* p = sheet.at(x, y);
        p[0] = p[1] = p[2] = kText;
      }
    }
  }
}

// The image scaled so that its longer side is `size`, into the sheet at (x0,
// y0), over the background (straight alpha): each thumbnail pixel averages
// the source pixels whose centres fall in its footprint (the nearest one when
// it is enlarged).
void draw_thumbnail(atmosphere::Srgb8Image& sheet, int x0, int y0, int size,
                    const atmosphere::Srgb8Image& image) {
  if (image.width <= 0 || image.height <= 0) return;
  const double scale = static_cast<double>(size) / std::max(image.width, image.height);
  const int w = std::max(1, static_cast<int>(std::lround(image.width * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(image.height * scale)));
  const int ox = x0 + (size - w) / 2, oy = y0 + (size - h) / 2;
  for (int ty = 0; ty < h; ++ty) {
    const int sy0 = static_cast<int>(std::ceil(ty / scale - 0.5));
    const int sy1 = std::max(sy0, static_cast<int>(std::ceil((ty + 1) / scale - 0.5)) - 1);
    for (int tx = 0; tx < w; ++tx) {
      const int sx0 = static_cast<int>(std::ceil(tx / scale - 0.5));
      const int sx1 = std::max(sx0, static_cast<int>(std::ceil((tx + 1) / scale - 0.5)) - 1);
      double sum[3] = {0.0, 0.0, 0.0};
      int n = 0;
      for (int sy = sy0; sy <= sy1; ++sy) {
        for (int sx = sx0; sx <= sx1; ++sx) {
          const std::uint8_t* s =
              image.at(std::clamp(sx, 0, image.width - 1), std::clamp(sy, 0, image.height - 1));
          const double alpha = image.channels == 4 ? s[3] / 255.0 : 1.0;
          for (int c = 0; c < 3; ++c) sum[c] += alpha * s[c] + (1.0 - alpha) * kBackground;
          ++n;
        }
      }
      std::uint8_t* p = sheet.at(ox + tx, oy + ty);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(std::lround(sum[c] / n));
    }
  }
}

}  // namespace

void contact_sheet_size(int cells, int columns, int thumbnail_size, int label_lines, int* width,
                        int* height) {
  columns = std::max(1, std::min(columns, std::max(cells, 1)));
  const int rows = (std::max(cells, 1) + columns - 1) / columns;
  *width = columns * (thumbnail_size + 2 * kSheetPad);
  *height = rows * (thumbnail_size + 3 * kSheetPad + label_lines * kSheetLineHeight);
}

atmosphere::Srgb8Image make_contact_sheet(const std::vector<ContactSheetCell>& cells, int columns,
                                          int thumbnail_size) {
  std::size_t lines = 0;
  for (const ContactSheetCell& c : cells) lines = std::max(lines, c.label.size());
  int width = 0, height = 0;
  contact_sheet_size(static_cast<int>(cells.size()), columns, thumbnail_size,
                     static_cast<int>(lines), &width, &height);
  columns = std::max(1, std::min(columns, std::max(static_cast<int>(cells.size()), 1)));
  atmosphere::Srgb8Image sheet(width, height, 3);
  std::fill(sheet.pixels.begin(), sheet.pixels.end(), kBackground);
  const int cell_w = thumbnail_size + 2 * kSheetPad;
  const int cell_h = thumbnail_size + 3 * kSheetPad + static_cast<int>(lines) * kSheetLineHeight;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const int x0 = static_cast<int>(i % columns) * cell_w;
    const int y0 = static_cast<int>(i / columns) * cell_h;
    if (cells[i].image)
      draw_thumbnail(sheet, x0 + kSheetPad, y0 + kSheetPad, thumbnail_size, *cells[i].image);
    for (std::size_t l = 0; l < cells[i].label.size(); ++l) {
      draw_text(sheet, x0 + kSheetPad,
                y0 + 2 * kSheetPad + thumbnail_size + static_cast<int>(l) * kSheetLineHeight,
                fit(cells[i].label[l], thumbnail_size));
    }
  }
  return sheet;
}

}  // namespace atmosphere_render
