#include "app/viewer/view_layout.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace voussoir::viewer {

std::vector<Viewport> layout_row(const Viewport& area, const std::vector<double>& fractions, int gap) {
  std::vector<Viewport> viewports;
  const int n = static_cast<int>(fractions.size());
  if (n == 0) return viewports;
  const double total = std::accumulate(fractions.begin(), fractions.end(), 0.0);
  const int usable = std::max(n, area.width - gap * (n - 1));
  double start = 0;
  int x = area.x;
  for (int k = 0; k < n; ++k) {
    const double end = start + (total > 0 ? fractions[k] / total : 1.0 / n);
    const int right = k == n - 1 ? area.x + area.width : area.x + int(std::lround(end * usable)) + gap * k;
    Viewport v{x, area.y, std::max(1, right - x), area.height};
    viewports.push_back(v);
    x = right + gap;
    start = end;
  }
  return viewports;
}

std::vector<ViewKind> parse_view_list(const std::string& list) {
  std::vector<ViewKind> kinds;
  std::stringstream stream(list);
  std::string item;
  while (std::getline(stream, item, ',')) {
    item.erase(std::remove_if(item.begin(), item.end(), ::isspace), item.end());
    if (item == "surface" || item == "3d") kinds.push_back(ViewKind::Surface3D);
    else if (item == "form" || item == "power") kinds.push_back(ViewKind::Form);
    else if (item == "force" || item == "reciprocal") kinds.push_back(ViewKind::Force);
    else if (item == "blocks") kinds.push_back(ViewKind::Blocks);
    else if (item == "all") kinds.insert(kinds.end(), {ViewKind::Surface3D, ViewKind::Form, ViewKind::Force, ViewKind::Blocks});
    else if (!item.empty())
      throw std::invalid_argument("unknown view '" + item + "' (use surface, form, force, blocks or all)");
  }
  if (kinds.empty()) throw std::invalid_argument("empty view list");
  return kinds;
}

void parse_size(const std::string& text, int& width, int& height) {
  const size_t x = text.find_first_of("xX");
  try {
    if (x == std::string::npos) throw std::invalid_argument("");
    size_t used_width = 0, used_height = 0;
    width = std::stoi(text.substr(0, x), &used_width);
    height = std::stoi(text.substr(x + 1), &used_height);
    if (used_width != x || used_height != text.size() - x - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("size '" + text + "' is not WIDTHxHEIGHT, e.g. 1440x540");
  }
  if (width < 16 || height < 16 || width > 16384 || height > 16384)
    throw std::invalid_argument("size '" + text + "' out of range (16..16384 pixels per side)");
  // llvmpipe refuses a 4x multisampled 16384x16384 framebuffer; 16384x8192
  // renders (5.9 GB resident on the tiny test scene).
  constexpr long long kMaxPixels = 16384LL * 8192;
  if (static_cast<long long>(width) * height > kMaxPixels)
    throw std::invalid_argument("size '" + text + "' has more than " + std::to_string(kMaxPixels) +
                                " pixels (16384x8192), more than the software renderer can hold");
}

}  // namespace voussoir::viewer
