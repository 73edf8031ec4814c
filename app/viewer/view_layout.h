#pragma once
// Side-by-side view layout (GL-free): views in a row separated by draggable
// gaps, each taking a fraction of the width. Also the `--views` list parser.

#include <string>
#include <vector>

#include "app/viewer/camera.h"
#include "app/viewer/structures.h"

namespace voussoir::viewer {

// Splits `area` into fractions.size() viewports in a row, `gap` pixels apart.
// Fractions are normalised to sum to 1.
std::vector<Viewport> layout_row(const Viewport& area, const std::vector<double>& fractions, int gap);

// "surface,form,force" -> view kinds; throws std::invalid_argument naming a
// bad entry. Accepted: surface (3d), form, force (reciprocal), blocks, all (the four).
std::vector<ViewKind> parse_view_list(const std::string& list);

// "WxH" -> (W, H), 16..16384 a side and at most 16384x8192 pixels in all;
// throws std::invalid_argument.
void parse_size(const std::string& text, int& width, int& height);

}  // namespace voussoir::viewer
