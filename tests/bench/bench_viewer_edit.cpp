// The CPU part of one live editing frame in the viewer (issue 6's 60 fps
// goal at 10k vertices): a weight drag with falloff (Liu et al. 2013 Sec. 5)
// through the viewer's EditSession (solve, store, scene geometry), then the
// views' structures. GPU upload and drawing are measured by
// `voussoir view SCENE --benchmark-frames N` (docs/performance.md).
//
//   bench_viewer_edit [GRID | SCENE.json ...]   GRID x GRID cells of a jittered grid with random weights
//                                               (default 32 100: 1089 and 10201 vertices), or a scene file
//
// Each scene drags its central circle's weight through one period of a sine
// (amplitude 50 %), the same gesture as the viewer's --benchmark-frames, and
// prints the median milliseconds of each part over the frames.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/viewer/edit_session.h"
#include "app/viewer/scene_geometry.h"
#include "app/viewer/view_builder.h"
#include "core/power/mesh_from_weights.h"
#include "core/scene_io.h"
#include "tests/support/editing_scenes.h"

using namespace voussoir;
using namespace voussoir::viewer;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

Scene regular_grid_scene(int cells) {
  test_support::EditingScene editing = test_support::random_weight_grid(cells, 1.0, 7);
  MeshFromWeightsOptions options;
  options.initial_triangles = editing.plan.F;
  const MeshFromWeightsResult result = mesh_from_weights(editing.scene, options);
  if (!result.success) {
    std::fprintf(stderr, "bench_viewer_edit: mesh_from_weights failed: %s\n", result.message.c_str());
    std::exit(3);
  }
  store_mesh_from_weights(result, editing.scene);
  return editing.scene;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> inputs(argv + 1, argv + argc);
  if (inputs.empty()) inputs = {"32", "100"};
  const int frames = 60;
  std::printf("| vertices | frames | solve (ms) | store + geometry (ms) | build views (ms) | CPU frame (ms) | "
              "topology changed | solver |\n|---|---|---|---|---|---|---|---|\n");
  for (const std::string& input : inputs) {
    EditSession session;
    const bool is_file = input.size() > 5 && input.substr(input.size() - 5) == ".json";
    session.load(is_file ? read_scene(input) : regular_grid_scene(std::atoi(input.c_str())), input);
    const int vertex = central_unsupported_vertex(session.geometry());
    const double base_weight = session.scene().weights[vertex];
    const Eigen::RowVector2d extent = session.scene().vertices.leftCols<2>().colwise().maxCoeff() -
                                      session.scene().vertices.leftCols<2>().colwise().minCoeff();
    const double sigma = 0.02 * extent.squaredNorm();  // the viewer's default falloff
    DisplayOptions display;
    std::vector<double> solve, session_rest, views, total;
    int topology_changes = 0;
    session.begin_weight_drag(vertex);
    for (int frame = 1; frame <= frames; ++frame) {
      const std::vector<std::vector<int>> previous = session.geometry().faces;
      const auto start = Clock::now();
      session.drag_weight(base_weight * (1.0 + 0.5 * std::sin(2 * M_PI * frame / 60.0)), sigma);
      const double drag_ms = ms_since(start);
      const auto built = Clock::now();
      const std::vector<ViewContents> contents = build_views(session.geometry(), display);
      const double views_ms = ms_since(built);
      if (!session.status().success) {
        std::fprintf(stderr, "bench_viewer_edit: frame %d: %s\n", frame, session.status().message.c_str());
        return 3;
      }
      topology_changes += session.geometry().faces != previous;
      solve.push_back(session.status().milliseconds);
      session_rest.push_back(drag_ms - session.status().milliseconds);
      views.push_back(views_ms);
      total.push_back(drag_ms + views_ms);
      if (contents.size() < 3) return 3;
    }
    session.end_weight_drag();
    std::printf("| %d | %d | %.2f | %.2f | %.2f | %.2f | %d of %d frames | %s |\n", session.scene().num_vertices(),
                frames, median(solve), median(session_rest), median(views), median(total), topology_changes, frames,
                session.status().solver.c_str());
  }
  return 0;
}
