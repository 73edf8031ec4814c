#pragma once
// Force-density histograms written as PNG for bench_processing fig6 (the
// histograms above the meshes of Liu et al. 2013 Fig. 6), with stb's easy font
// for the labels.

#include <Eigen/Core>
#include <stb_easy_font.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/power/hodge_star.h"

namespace voussoir::bench {

struct Canvas {
  int width, height;
  std::vector<unsigned char> pixels;
  Canvas(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h * 3, 255) {}
  void fill(int x0, int y0, int x1, int y1, unsigned char r, unsigned char g, unsigned char b) {
    for (int y = std::max(0, y0); y < std::min(height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(width, x1); ++x) {
        unsigned char* p = &pixels[(static_cast<size_t>(y) * width + x) * 3];
        p[0] = r, p[1] = g, p[2] = b;
      }
  }
  // stb_easy_font quads, scaled.
  void text(int x, int y, const std::string& message, int scale = 2) {
    static char buffer[99999];
    const int quads = stb_easy_font_print(0, 0, const_cast<char*>(message.c_str()), nullptr, buffer, sizeof(buffer));
    const float* vertices = reinterpret_cast<const float*>(buffer);
    for (int q = 0; q < quads; ++q) {
      const float* v = vertices + q * 16;  // 4 vertices of x, y, z, color
      fill(x + static_cast<int>(v[0] * scale), y + static_cast<int>(v[1] * scale), x + static_cast<int>(v[8] * scale),
           y + static_cast<int>(v[9] * scale), 20, 20, 20);
    }
  }
};

// One panel per data set: a bar chart of force densities over [0, top] in `bins` bins.
inline bool write_histograms(const std::string& path, const std::vector<std::string>& titles,
                      const std::vector<std::vector<double>>& data, double top, int bins = 30) {
  const int panel_width = 420, panel_height = 300, margin = 40;
  Canvas canvas(static_cast<int>(titles.size()) * panel_width, panel_height);
  int highest = 1;
  std::vector<std::vector<int>> counts;
  for (const auto& values : data) {
    std::vector<int> count(static_cast<size_t>(bins), 0);
    for (double v : values) count[static_cast<size_t>(std::clamp(static_cast<int>(v / top * bins), 0, bins - 1))]++;
    highest = std::max(highest, *std::max_element(count.begin(), count.end()));
    counts.push_back(count);
  }
  for (size_t p = 0; p < data.size(); ++p) {
    const int x0 = static_cast<int>(p) * panel_width + margin, y_base = panel_height - margin;
    const int plot_width = panel_width - 2 * margin, plot_height = panel_height - 2 * margin - 20;
    canvas.fill(x0, y_base, x0 + plot_width, y_base + 2, 0, 0, 0);
    canvas.fill(x0, y_base - plot_height, x0 + 2, y_base, 0, 0, 0);
    for (int b = 0; b < bins; ++b) {
      const int bar = counts[p][static_cast<size_t>(b)] * plot_height / highest;
      canvas.fill(x0 + 2 + b * plot_width / bins, y_base - bar, x0 + (b + 1) * plot_width / bins, y_base, 40, 90, 200);
    }
    canvas.text(x0, 8, titles[p]);
    canvas.text(x0, y_base + 8, "0");
    char label[64];
    std::snprintf(label, sizeof(label), "%.2f", top);
    canvas.text(x0 + plot_width - 30, y_base + 8, label);
    std::snprintf(label, sizeof(label), "max count %d", highest);
    canvas.text(x0 + plot_width - 140, 30, label, 1);
  }
  return stbi_write_png(path.c_str(), canvas.width, canvas.height, 3, canvas.pixels.data(), canvas.width * 3) != 0;
}

inline std::vector<double> interior_values(const Eigen::MatrixX3i& F, int n, const Eigen::VectorXd& values) {
  const TriangleEdgeTopology topology = triangle_edge_topology(F, n);
  std::vector<double> out;
  for (Eigen::Index e = 0; e < values.size(); ++e)
    if (!topology.is_boundary(e)) out.push_back(values(e));
  return out;
}

}  // namespace voussoir::bench
