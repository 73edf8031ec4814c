#include "app/viewer/offscreen_render.h"

#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <stdexcept>

#include "app/viewer/frame_target.h"
#include "app/viewer/osmesa_context.h"
#include "app/viewer/view_layout.h"
#include "app/viewer/view_set.h"

namespace voussoir::viewer {

std::vector<ViewKind> default_view_kinds(const Scene& scene) {
  std::vector<ViewKind> kinds{ViewKind::Surface3D, ViewKind::Form, ViewKind::Force};
  if (scene.blocks && !scene.blocks->blocks.empty()) kinds.push_back(ViewKind::Blocks);
  return kinds;
}

float pane_scale(const OffscreenRenderOptions& options) {
  const int panes = std::max<int>(1, static_cast<int>(options.views.size()));
  const float pane_width = float(options.width) / float(panes);
  return std::min(pane_width, float(options.height)) / 480.0f;
}

OffscreenImage render_scene_offscreen(const SceneGeometry& geometry, const OffscreenRenderOptions& options) {
  OsmesaContext context;
  if (!context.create()) throw std::runtime_error(context.error_message());

  OffscreenImage image;
  image.width = options.width;
  image.height = options.height;
  {
    FrameTarget target;
    target.resize(options.width, options.height);
    ViewSet views;
    std::string error;
    if (!views.initialize(&error)) throw std::runtime_error(error);
    DisplayOptions display = options.display;
    const float scale = pane_scale(options);
    display.pixel_scale = std::clamp(scale, 0.5f, 2.0f);
    views.set_geometry(geometry, display);

    std::vector<ViewPane> panes;
    image.viewports = layout_row({0, 0, options.width, options.height},
                                 std::vector<double>(options.views.size(), 1.0), 2);
    for (size_t k = 0; k < options.views.size(); ++k) {
      ViewPane pane;
      pane.kind = options.views[k];
      pane.viewport = image.viewports[k];
      panes.push_back(pane);
    }

    IMGUI_CHECKVERSION();
    ImGuiContext* imgui = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(float(options.width), float(options.height));
    io.DeltaTime = 1.0f / 60.0f;
    load_ui_font(std::clamp(15.0f * scale, 9.0f, 30.0f));
    ImGui_ImplOpenGL3_Init("#version 330 core");
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();

    if (options.decorations)
      for (ViewPane& pane : panes) pane.rows = reserved_rows(pane.viewport, views.contents(pane.kind), 1.0);
    target.bind_for_drawing();
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    views.draw(panes, options.height, ImGui::GetForegroundDrawList(), options.decorations);
    ImGui::Render();
    glViewport(0, 0, options.width, options.height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glFinish();
    target.resolve();
    image.rgba = target.read();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(imgui);
  }
  return image;
}

}  // namespace voussoir::viewer
