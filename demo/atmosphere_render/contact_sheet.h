// A labelled contact sheet: thumbnails in a grid, each with its text below it
// (stb_easy_font's bitmap font, rasterised on the CPU), written as one PNG.
//
// Layout (docs/sweeps.md): every cell is kPad + T + kPad wide and kPad + T +
// kPad + L * kLineHeight + kPad tall, where T is the thumbnail size (the longer
// side of every thumbnail; images are scaled to it, keeping their aspect) and L
// the most label lines of any cell; the sheet is columns x ceil(cells /
// columns) cells.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "atmosphere/image_io.h"
#include "atmosphere/result.h"

namespace atmosphere_render {

struct ContactSheetCell {
  std::optional<atmosphere::Srgb8Image> image;  // nothing: an empty cell (e.g. a missing point)
  std::vector<std::string> label;               // lines, cut to the cell's width
};

constexpr int kSheetPad = 4;
constexpr int kSheetLineHeight = 10;

// The sheet's size for `cells` cells of `label_lines` lines.
void contact_sheet_size(int cells, int columns, int thumbnail_size, int label_lines, int* width,
                        int* height);

// The sheet (RGB).
atmosphere::Srgb8Image make_contact_sheet(const std::vector<ContactSheetCell>& cells, int columns,
                                          int thumbnail_size);

}  // namespace atmosphere_render
