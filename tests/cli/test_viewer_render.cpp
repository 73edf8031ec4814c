// Offscreen renders (`voussoir render`, OSMesa) of the test scene and the
// examples: compared with tests/data/reference/*.png within a tolerance
// (per-pixel channel difference > 40 counts as different; at most 1.5% of
// the pixels may differ), and each view checked to be non-empty and to show
// its structures' colours. VOUSSOIR_UPDATE_REFERENCES=1 rewrites the
// references instead of comparing.

#include <gtest/gtest.h>
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "app/viewer/block_geometry.h"
#include "app/viewer/camera.h"
#include "app/viewer/scene_geometry.h"
#include "app/viewer/view_builder.h"
#include "app/viewer/view_guides.h"
#include "app/viewer/view_layout.h"
#include "core/scene_io.h"
#include "core/tna/scene_horizontal.h"
#include "tests/support/param_name.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return &rgb[3 * (size_t(y) * width + x)]; }
};

Image load(const std::string& path) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
  if (!data) return image;
  image.rgb.assign(data, data + size_t(image.width) * image.height * 3);
  stbi_image_free(data);
  return image;
}

std::string render_path(const std::string& name) {
  return voussoir::test_support::test_path(name + ".png");
}

// The exit code of `voussoir render` (-1 when it did not exit normally).
int render_exit_code(const std::string& scene, const std::string& out, const std::string& extra,
                     const std::string& size) {
  const std::string command = "'" + voussoir::test_support::voussoir_binary() + "' render '" + scene + "' -o '" + out +
                              "' --size " + size + " " + extra + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string render(const std::string& scene, const std::string& name, const std::string& extra = "",
                   const std::string& size = "480x270") {
  const std::string out = render_path(name);
  EXPECT_EQ(render_exit_code(scene, out, extra, size), 0) << scene << " " << extra;
  return out;
}

// Fraction of the pixels in [x0, x1) whose colour is within `tolerance` of `rgb`.
double fraction_near(const Image& image, int x0, int x1, int r, int g, int b, int tolerance) {
  long hits = 0, total = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = x0; x < x1; ++x, ++total) {
      const unsigned char* p = image.at(x, y);
      if (std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance && std::abs(p[2] - b) <= tolerance) ++hits;
    }
  return total ? double(hits) / total : 0;
}

// Pixels of columns [x0, x1) whose chromaticity (r, g, b) / (r + g + b) is
// within `tolerance` of `rgb`'s: a shaded face keeps its colour's hue and
// saturation while its brightness varies. Dark pixels (edges) do not count.
long pixels_of_hue(const Image& image, int x0, int x1, const Eigen::Vector3f& rgb, double tolerance) {
  const double sum = rgb.sum();
  long hits = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = image.at(x, y);
      const double s = double(p[0]) + p[1] + p[2];
      if (s < 90) continue;
      const double dr = p[0] / s - rgb[0] / sum, dg = p[1] / s - rgb[1] / sum;
      if (std::sqrt(dr * dr + dg * dg) < tolerance) ++hits;
    }
  return hits;
}

// Fraction of pixels that are neither the view background nor its border.
double fraction_not_background(const Image& image, int x0, int x1) {
  const unsigned char* background = image.at((x0 + x1) / 2, image.height / 2 - 120);  // near the top, under the title
  long hits = 0, total = 0;
  for (int y = 25; y < image.height - 40; ++y)
    for (int x = x0 + 2; x < x1 - 2; ++x, ++total) {
      const unsigned char* p = image.at(x, y);
      if (std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) + std::abs(p[2] - background[2]) > 30) ++hits;
    }
  return total ? double(hits) / total : 0;
}

void compare_with_reference(const std::string& rendered, const std::string& reference_name) {
  const std::string reference = std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/reference/" + reference_name;
  if (std::getenv("VOUSSOIR_UPDATE_REFERENCES")) {
    std::filesystem::copy_file(rendered, reference, std::filesystem::copy_options::overwrite_existing);
    GTEST_SKIP() << "updated " << reference;
  }
  const Image a = load(rendered), b = load(reference);
  ASSERT_GT(a.width, 0) << rendered;
  ASSERT_GT(b.width, 0) << "missing reference " << reference << " (VOUSSOIR_UPDATE_REFERENCES=1 writes it)";
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  long different = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])));
    if (worst > 40) ++different;
  }
  const double fraction = double(different) / (a.width * a.height);
  EXPECT_LT(fraction, 0.015) << rendered << " differs from " << reference << " in " << different << " pixels";
}

}  // namespace

TEST(ViewerRender, PowerGridVaultMatchesReferenceAndShowsEveryStructure) {
  const std::string scene = std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/power_grid_vault.json";
  const std::string out = render(scene, "power_grid_vault");
  const Image image = load(out);
  ASSERT_EQ(image.width, 480);
  ASSERT_EQ(image.height, 270);
  const int third = 480 / 3;
  for (int v = 0; v < 3; ++v) EXPECT_GT(fraction_not_background(image, v * third, (v + 1) * third), 0.05) << "view " << v;
  // Supports (red) in the surface and form views; power circles (orange) in the form view;
  // force-density colours (viridis yellow for the largest q) in every view.
  EXPECT_GT(fraction_near(image, 0, third, 214, 48, 38, 40), 0.001);
  EXPECT_GT(fraction_near(image, third, 2 * third, 214, 48, 38, 40), 0.001);
  EXPECT_GT(fraction_near(image, third, 2 * third, 237, 140, 31, 45), 0.002);
  for (int v = 0; v < 3; ++v) EXPECT_GT(fraction_near(image, v * third, (v + 1) * third, 253, 231, 37, 45), 0.002) << v;
  compare_with_reference(out, "power_grid_vault_480x270.png");
}

TEST(ViewerRender, SingleViews) {
  const std::string scene = std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/power_grid_vault.json";
  const Image force = load(render(scene, "force_only", "--views force --no-labels"));
  ASSERT_EQ(force.width, 480);
  EXPECT_GT(fraction_not_background(force, 0, 480), 0.05);
  compare_with_reference(render(scene, "surface_only", "--views surface --no-labels"), "power_grid_vault_surface_480x270.png");
}

class ViewerRenderOfExample : public testing::TestWithParam<const char*> {};

TEST_P(ViewerRenderOfExample, ShowsTheSurfaceTheFormDiagramAndTheSupports) {
  const char* example = GetParam();
  const std::string path = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/" + example + ".json";
  std::string name = example;
  std::replace(name.begin(), name.end(), '/', '_');
  const std::string out = render(path, name);
  const Image image = load(out);
  ASSERT_EQ(image.width, 480) << example;
  EXPECT_GT(fraction_not_background(image, 0, 160), 0.03) << example;  // the surface
  EXPECT_GT(fraction_not_background(image, 160, 320), 0.03) << example;  // the form diagram
  EXPECT_GT(fraction_near(image, 0, 160, 214, 48, 38, 40), 0.0003) << example;  // supports
  if (name == "power_convex_vault") {
    // Weights only: the mesh comes from mesh_from_weights, circles and the force diagram show.
    EXPECT_GT(fraction_near(image, 160, 320, 237, 140, 31, 45), 0.001) << example;
    EXPECT_GT(fraction_not_background(image, 320, 480), 0.03) << example;
  }
  // The lead's square vault is stable: compare it with its reference too.
  if (name == "square_vault") compare_with_reference(out, "square_vault_480x270.png");
}

INSTANTIATE_TEST_SUITE_P(Examples, ViewerRenderOfExample,
                         testing::Values("square_vault", "circular_vault", "power/convex_vault"),
                         voussoir::test_support::ParamName());

TEST(ViewerRender, BlocksViewShowsEveryBlockColourBesideTheOtherViews) {
  using namespace voussoir;
  const std::string scene = std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/blocks_barrel.json";
  // Without --views a scene with blocks gets the blocks pane after surface, form and force.
  const Image image = load(render(scene, "blocks_default", "--no-labels"));
  ASSERT_EQ(image.width, 480);
  const auto panes = viewer::layout_row({0, 0, 480, 270}, {1, 1, 1, 1}, 2);
  const int x0 = panes[3].x, x1 = panes[3].x + panes[3].width;
  long drawn = 0, total = 0;
  const unsigned char* background = image.at(x0 + 3, 3);
  for (int y = 0; y < image.height; ++y)
    for (int x = x0 + 2; x < x1 - 2; ++x, ++total) {
      const unsigned char* p = image.at(x, y);
      drawn += std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) + std::abs(p[2] - background[2]) > 30;
    }
  EXPECT_GT(double(drawn) / total, 0.08) << "blocks pane";
  EXPECT_GT(fraction_not_background(image, 0, panes[0].width), 0.03) << "surface pane";

  // Alone and larger: every colour the blocks were given shows (the palette's grey is too near the
  // background's chromaticity to tell apart), and the support blocks' red edges.
  const Image blocks = load(render(scene, "blocks_only", "--views blocks --no-labels", "480x360"));
  ASSERT_EQ(blocks.width, 480);
  const viewer::BlockGeometry g = viewer::build_block_geometry(*read_scene(scene).blocks);
  std::set<int> used(g.palette_index.begin(), g.palette_index.end());
  EXPECT_GE(used.size(), 4u);
  for (int color : used) {
    const Eigen::Vector3f rgb = viewer::block_palette()[color];
    if ((rgb / rgb.sum() - Eigen::Vector3f::Constant(1.0f / 3)).norm() < 0.03f) continue;
    EXPECT_GT(pixels_of_hue(blocks, 0, 480, rgb, 0.012), 40) << "palette colour " << color;
  }
  EXPECT_GT(fraction_near(blocks, 0, 480, 214, 48, 38, 40), 0.001);
}

// Pixels of a pane (2 px inside its border) that differ from `background` by more than 30.
long drawn_pixels(const Image& image, const voussoir::viewer::Viewport& pane, const unsigned char* background) {
  long drawn = 0;
  for (int y = pane.y + 2; y < pane.y + pane.height - 2; ++y)
    for (int x = pane.x + 2; x < pane.x + pane.width - 2; ++x) {
      const unsigned char* p = image.at(x, y);
      drawn += std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) + std::abs(p[2] - background[2]) > 30;
    }
  return drawn;
}

// An unsolved best-fit input renders its target (3D pane) and its domain and
// supports (form pane), exit 0; a scene with nothing to draw, or views that
// have nothing, exit 2 and write nothing.
TEST(ViewerRender, UnsolvedBestFitInputShowsItsTargetAndEmptyRendersAreRefused) {
  using namespace voussoir;
  const std::string bumps = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/bumps.json";
  const Image image = load(render(bumps, "bumps_unsolved"));
  ASSERT_EQ(image.width, 480);
  const auto panes = viewer::layout_row({0, 0, 480, 270}, {1, 1, 1}, 2);
  const viewer::Viewport& surface = panes[0];
  const unsigned char* background = image.at(surface.x + surface.width - 4, surface.height - 4);
  EXPECT_GT(double(drawn_pixels(image, surface, background)) / (surface.width * surface.height), 0.15);
  // The target's blue and the supports' red in the 3D pane; the supports in the plan pane.
  EXPECT_GT(pixels_of_hue(image, surface.x, surface.x + surface.width, Eigen::Vector3f(0.55f, 0.68f, 0.92f), 0.03), 2000);
  EXPECT_GT(fraction_near(image, 0, panes[0].width, 214, 48, 38, 40), 0.001);
  EXPECT_GT(fraction_near(image, panes[1].x, panes[1].x + panes[1].width, 214, 48, 38, 40), 0.001);

  const std::string empty_scene = voussoir::test_support::test_path("empty.json");
  std::ofstream(empty_scene) << R"({"vertices": []})";
  const std::pair<std::string, std::string> refused[] = {{empty_scene, ""}, {bumps, "--views force"}};
  for (const auto& [scene, extra] : refused) {
    const std::string out = render_path("refused");
    std::filesystem::remove(out);
    EXPECT_EQ(render_exit_code(scene, out, extra, "480x270"), 2) << scene << " " << extra;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

// At extreme sizes titles wrap and legends shrink and move so that nothing
// of them is cut off: the decorations (the difference with --no-labels) are
// there, in the title band and in the bottom quarter of every pane, and never
// in the band 2-4 px inside a pane's border (at 200x100 no legend: it gives way).
// Markers shrink with the panes.
TEST(ViewerRender, ExtremeSizesKeepTitlesAndLegendsInsideEveryPane) {
  using namespace voussoir;
  const std::string scene = std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/power_grid_vault.json";
  const std::pair<int, int> sizes[] = {{3840, 1080}, {400, 1600}, {200, 100}};
  for (const auto& [width, height] : sizes) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    SCOPED_TRACE(size);
    // Without the guides: the ground grid reaches past the model towards the border, and the fit with labels
    // leaves their rows free (the model moves), so only the labels may differ in the band.
    const std::string guides = "--no-axes --no-grid --no-scale-bar ";
    const Image labelled = load(render(scene, "extreme_" + size, guides, size));
    const Image bare = load(render(scene, "extreme_bare_" + size, guides + "--no-labels", size));
    ASSERT_EQ(labelled.width, width);
    ASSERT_EQ(bare.height, height);
    for (const viewer::Viewport& pane : viewer::layout_row({0, 0, width, height}, {1, 1, 1}, 2)) {
      long in_band = 0, at_top = 0, at_bottom = 0;
      for (int y = pane.y; y < pane.y + pane.height; ++y)
        for (int x = pane.x; x < pane.x + pane.width; ++x) {
          const unsigned char *a = labelled.at(x, y), *b = bare.at(x, y);
          if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) <= 60) continue;
          const int inset = std::min({x - pane.x, pane.x + pane.width - 1 - x, y - pane.y, pane.y + pane.height - 1 - y});
          in_band += inset >= 2 && inset <= 4;
          at_top += y < pane.y + pane.height / 4 && inset > 4;
          at_bottom += y >= pane.y + 3 * pane.height / 4 && inset > 4;
        }
      EXPECT_EQ(in_band, 0) << "pane at x " << pane.x;
      EXPECT_GT(at_top, 20) << "title of pane at x " << pane.x;
      // At 200x100 the legend would take over a quarter of the pane: it gives way (layout_decorations).
      if (height > 100) EXPECT_GT(at_bottom, 20) << "legend of pane at x " << pane.x;
    }
    // Supports (red) cover a small part of the form pane, however narrow it is.
    const auto panes = viewer::layout_row({0, 0, width, height}, {1, 1, 1}, 2);
    const unsigned char* background = bare.at(panes[1].x + 3, panes[1].y + 3);
    const double red = fraction_near(bare, panes[1].x, panes[1].x + panes[1].width, 214, 48, 38, 40);
    const double drawn = double(drawn_pixels(bare, panes[1], background)) / (panes[1].width * height);
    EXPECT_LT(red, 0.25 * drawn);
  }
}

// At 200x100 (panes 65 x 100, text at its smallest, 9 px) the titles and the
// model do not overlap: the title's dark ink is nowhere inside the model's
// box. The model's pixels are those the colour scale changes (the networks,
// linear against quantile: the titles are the same in both); the guides,
// which are drawn over the model on purpose, are off.
TEST(ViewerRender, TinyPanesKeepTheTitlesOffTheModel) {
  // At this size its power diagram, circles and vertex dots are hidden (level of detail): no grey but the text.
  const std::string scene = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/square_vault.json";
  const std::string guides = "--no-axes --no-grid --no-scale-bar ";
  const Image linear = load(render(scene, "tiny_linear", guides, "200x100"));
  const Image quantile = load(render(scene, "tiny_quantile", guides + "--color-scale quantile", "200x100"));
  ASSERT_EQ(linear.width, 200);
  ASSERT_EQ(quantile.height, 100);
  for (const voussoir::viewer::Viewport& pane : voussoir::viewer::layout_row({0, 0, 200, 100}, {1, 1, 1}, 2)) {
    SCOPED_TRACE("pane at x " + std::to_string(pane.x));
    int x0 = pane.x + pane.width, x1 = -1, y0 = pane.height, y1 = -1;
    long model = 0;
    for (int y = pane.y + 1; y < pane.y + pane.height - 1; ++y)
      for (int x = pane.x + 1; x < pane.x + pane.width - 1; ++x) {
        const unsigned char *a = linear.at(x, y), *b = quantile.at(x, y);
        if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) <= 60) continue;
        ++model;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    ASSERT_GT(model, 20) << "no network recoloured by the scale";
    // The ink (40, 42, 48) over a light background: neutral grey, blue at least red.
    const auto ink = [](const unsigned char* p) {
      return std::max({p[0], p[1], p[2]}) < 160 && std::abs(p[1] - p[0]) <= 6 && p[2] - p[0] >= -4;
    };
    long title = 0, inside = 0;
    for (int y = pane.y + 1; y < pane.y + pane.height - 1; ++y)
      for (int x = pane.x + 1; x < pane.x + pane.width - 1; ++x) {
        if (!ink(linear.at(x, y)) || !ink(quantile.at(x, y))) continue;
        ++title;
        inside += x >= x0 && x <= x1 && y >= y0 && y <= y1;
      }
    EXPECT_GT(title, 8) << "no title";
    EXPECT_EQ(inside, 0) << "title pixels inside the model's box [" << x0 << ", " << x1 << "] x [" << y0 << ", " << y1
                         << "] of " << title;
  }
}

// The flat circular vault is solved on load by `view` and by `render` alike:
// the viewer's headless picture and render's are the same pixels.
TEST(ViewerRender, ViewAndRenderShowTheSamePictureOfAFlatNetwork) {
  const std::string scene = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/circular_vault.json";
  const std::string folder = voussoir::test_support::test_path("view_fallback");
  std::filesystem::remove_all(folder);
  const std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY '" + voussoir::test_support::voussoir_binary() + "' view '" + scene +
                              "' --headless-fallback '" + folder + "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const Image viewed = load(folder + "/views.png");
  const std::string out = render_path("circular_default");
  ASSERT_EQ(render_exit_code(scene, out, "", "1440x540"), 0);
  const Image rendered = load(out);
  ASSERT_EQ(viewed.width, 1440);
  ASSERT_EQ(rendered.width, viewed.width);
  ASSERT_EQ(rendered.height, viewed.height);
  EXPECT_TRUE(rendered.rgb == viewed.rgb);
}

// Force densities without a force diagram: the reciprocal diagram integrated
// from q is drawn when the plan is in horizontal equilibrium (the circular
// vault after `horizontal`, its diagram dropped); the colour options change
// the picture and a bad range is refused with nothing written.
TEST(ViewerRender, ReciprocalOfForceDensitiesAndColourOptions) {
  const std::string source = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/circular_vault.json";
  voussoir::Scene vault = voussoir::read_scene(source);
  voussoir::solve_scene_horizontal(vault, source);
  vault.force_diagram.reset();
  const std::string balanced = voussoir::test_support::test_path("balanced_vault.json");
  voussoir::write_scene(vault, balanced);
  const Image image = load(render(balanced, "balanced_vault", "--no-labels"));
  ASSERT_EQ(image.width, 480);
  EXPECT_GT(fraction_not_background(image, 320, 480), 0.03) << "the force pane";
  const Image unbalanced = load(render(source, "unbalanced_vault", "--no-labels"));
  EXPECT_LT(fraction_not_background(unbalanced, 320, 480), 0.005) << "no diagram: only the message (no labels)";

  const Image linear = load(render(balanced, "vault_linear", "--no-labels --color-by horizontal-force"));
  const Image quantile =
      load(render(balanced, "vault_quantile", "--no-labels --color-by horizontal-force --color-scale quantile"));
  ASSERT_EQ(linear.rgb.size(), quantile.rgb.size());
  long differ = 0;
  for (size_t k = 0; k < linear.rgb.size(); ++k) differ += std::abs(linear.rgb[k] - quantile.rgb[k]) > 40;
  EXPECT_GT(differ, 500) << "quantile colours differ from linear";
  const std::string refused = render_path("refused_range");
  std::filesystem::remove(refused);
  EXPECT_EQ(render_exit_code(balanced, refused, "--color-scale log --color-range 0,1", "480x270"), 2);
  EXPECT_EQ(render_exit_code(balanced, refused, "--color-range 2,1", "480x270"), 2);
  EXPECT_FALSE(std::filesystem::exists(refused));
}

namespace {

// Pixels of `image` in the box [x0, x1) x [y0, y1) within `tolerance` of `rgb` in every channel.
long count_near(const Image& image, int x0, int x1, int y0, int y1, int r, int g, int b, int tolerance) {
  long hits = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
      const unsigned char* p = image.at(x, y);
      hits += std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance && std::abs(p[2] - b) <= tolerance;
    }
  return hits;
}

// The 3D view as `render --views surface --size WxH` frames it: its viewport and camera.
struct SurfaceFrame {
  voussoir::viewer::Viewport viewport;
  voussoir::viewer::CameraOrbit camera;
  voussoir::viewer::ViewContents view;
  glm::dvec3 screen(const Eigen::Vector3d& p) const {
    return camera.world_to_screen({p.x(), p.y(), p.z()}, viewport.width, viewport.height);
  }
};

SurfaceFrame surface_frame(const voussoir::viewer::SceneGeometry& geometry, int width, int height) {
  using namespace voussoir::viewer;
  SurfaceFrame frame;
  frame.viewport = layout_row({0, 0, width, height}, {1}, 2)[0];
  frame.view = build_views(geometry, DisplayOptions())[kSurfaceView];
  frame.camera.fit(glm::dvec3(frame.view.lo), glm::dvec3(frame.view.hi), double(frame.viewport.width) / frame.viewport.height);
  return frame;
}

}  // namespace

// The 3D view's guides at 320x240: the axes' red, green and blue in the
// bottom right corner; the grid's colour where its lines nearest the camera
// project (and not without it); load arrows (orange) just above the loaded
// vertices, reaction arrows (green) at the supports.
TEST(ViewerRender, AxesGridScaleBarAndForceArrowsIn3DView) {
  using namespace voussoir;
  const std::string scene = std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/power_grid_vault.json";
  const int w = 320, h = 240;
  const std::string size = "320x240";
  const Image guides = load(render(scene, "guides_on", "--views surface --no-labels", size));
  const Image bare = load(render(scene, "guides_off", "--views surface --no-labels --no-axes --no-grid --no-scale-bar", size));
  ASSERT_EQ(guides.width, w);
  ASSERT_EQ(bare.width, w);

  // Axes triad: x red, y green, z blue, bottom right.
  const int corner = 60;
  const int colours[3][3] = {{214, 39, 40}, {44, 160, 44}, {31, 90, 220}};
  for (const auto& c : colours) {
    EXPECT_GT(count_near(guides, w - corner, w, h - corner, h, c[0], c[1], c[2], 30), 8) << c[0] << "," << c[1];
    EXPECT_LE(count_near(bare, w - corner, w, h - corner, h, c[0], c[1], c[2], 30), 2) << c[0] << "," << c[1];
  }

  // Grid: sample its outer lines nearest the camera (x and y at the grid's high end, in front of the model).
  const viewer::SceneGeometry geometry = viewer::build_scene_geometry(read_scene(scene), scene);
  const SurfaceFrame frame = surface_frame(geometry, w, h);
  const viewer::GroundGrid grid = viewer::ground_grid(
      Eigen::Vector3d(frame.view.lo.x, frame.view.lo.y, frame.view.lo.z),
      Eigen::Vector3d(frame.view.hi.x, frame.view.hi.y, frame.view.hi.z),
      viewer::ground_height(geometry.vertices, geometry.supported));
  auto grid_pixel_near = [&](const Image& image, const glm::dvec3& at) {
    const int x = frame.viewport.x + int(std::lround(at.x)), y = frame.viewport.y + int(std::lround(at.y));
    return count_near(image, x - 1, x + 2, y - 1, y + 2, 199, 201, 207, 6) > 0;
  };
  int visible = 0, on = 0, off = 0;
  for (int k = 1; k < 20; ++k) {
    const double s = k / 20.0;
    for (const Eigen::Vector3d& p :
         {Eigen::Vector3d(grid.hi.x(), grid.lo.y() + s * (grid.hi.y() - grid.lo.y()), grid.z),
          Eigen::Vector3d(grid.lo.x() + s * (grid.hi.x() - grid.lo.x()), grid.hi.y(), grid.z)}) {
      const glm::dvec3 at = frame.screen(p);
      if (at.z < -1 || at.z > 1 || at.x < 4 || at.y < 4 || at.x > frame.viewport.width - 4 ||
          at.y > frame.viewport.height - 4 || (at.x > w - corner && at.y > h - corner))
        continue;
      ++visible;
      on += grid_pixel_near(guides, at);
      off += grid_pixel_near(bare, at);
    }
  }
  ASSERT_GT(visible, 10);
  EXPECT_GT(on, 0.7 * visible) << on << " of " << visible;
  EXPECT_LT(off, 0.1 * visible) << off << " of " << visible;
  EXPECT_GT(count_near(guides, 0, w, 0, h, 199, 201, 207, 6), 300);

  // Load arrows: orange pixels, just above the central vertex.
  const Image loads = load(render(scene, "guides_loads", "--views surface --no-labels --no-grid --loads", size));
  // (Without arrows a few pixels are orange too: the supports' red blended over the yellow edges.)
  EXPECT_GT(count_near(loads, 0, w, 0, h, 230, 128, 20, 45) - count_near(bare, 0, w, 0, h, 230, 128, 20, 45), 300);
  const int centre = viewer::central_unsupported_vertex(geometry);
  ASSERT_GE(centre, 0);
  ASSERT_GT(geometry.loads[centre], 0);
  const glm::dvec3 at = frame.screen(geometry.vertices.row(centre).transpose());
  const int cx = frame.viewport.x + int(at.x), cy = frame.viewport.y + int(at.y);
  EXPECT_GT(count_near(loads, cx - 3, cx + 4, cy - 14, cy - 1, 230, 128, 20, 45), 4) << "just above the vertex";
  EXPECT_LE(count_near(bare, cx - 3, cx + 4, cy - 14, cy - 1, 230, 128, 20, 45), 1);

  // Reaction arrows: green pixels that were not there, some at every support's projection.
  const Image reactions = load(render(scene, "guides_reactions", "--views surface --no-labels --no-grid --reactions", size));
  EXPECT_GT(count_near(reactions, 0, w, 0, h, 25, 140, 97, 35) - count_near(bare, 0, w, 0, h, 25, 140, 97, 35), 200);
}

// A scene with a thickness (blocks): the translucent intrados and extrados
// change the 3D pane; --no-thickness leaves it as without a thickness.
TEST(ViewerRender, ShellThicknessIsDrawnAndSwitchable) {
  const std::string scene = std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/blocks_barrel.json";
  const Image shell = load(render(scene, "thickness_on", "--views surface --no-labels", "320x240"));
  const Image plain = load(render(scene, "thickness_off", "--views surface --no-labels --no-thickness", "320x240"));
  ASSERT_EQ(shell.rgb.size(), plain.rgb.size());
  long differ = 0;
  for (size_t k = 0; k < shell.rgb.size(); k += 3)
    differ += std::abs(shell.rgb[k] - plain.rgb[k]) + std::abs(shell.rgb[k + 1] - plain.rgb[k + 1]) +
                  std::abs(shell.rgb[k + 2] - plain.rgb[k + 2]) > 20;
  EXPECT_GT(differ, 0.03 * 320 * 240) << differ;
}
