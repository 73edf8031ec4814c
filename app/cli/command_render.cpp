// voussoir render SCENE.json -o OUT.png|OUT.jpg [--views LIST] [--size WxH]: the
// viewer's views side by side, drawn offscreen through OSMesa (no display).

#include <iostream>
#include <memory>

#include "app/cli/color_options.h"
#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "app/cli/guide_options.h"
#include "app/viewer/image_file.h"
#include "app/viewer/offscreen_render.h"
#include "app/viewer/scene_on_load.h"
#include "app/viewer/view_layout.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_render_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, views = "surface,form,force", size = "1440x540";
    bool no_labels = false, color_surface = false;
    ColorArguments colors;
    viewer::GuideOptions guides;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "render",
      "Render a scene's views side by side into a PNG or JPEG without a display (OSMesa): the 3D surface, the "
      "form diagram with the power diagram and power circles, the reciprocal force diagram, and the blocks when "
      "the scene has them; an unsolved best-fit input shows its target, domain and supports. Same picture as the "
      "viewer. Exit 2 when nothing can be drawn.");
  command->add_option("input", args->input, "Scene file (docs/scene-format.md)")->required()->check(InputFile);
  command->add_option("-o,--output", args->output, "Output picture, .png or .jpg (written atomically)")->required();
  CLI::Option* views = command->add_option(
      "--views", args->views,
      "Comma-separated views: surface, form, force, blocks, all (default: surface,form,force, and blocks "
      "when the scene has blocks)");
  CLI::Option* size = command->add_option("--size", args->size, "Picture size WIDTHxHEIGHT in pixels")
                          ->capture_default_str();
  command->add_flag("--no-labels", args->no_labels, "Leave out titles and legends");
  command->add_flag("--color-surface", args->color_surface,
                    "Colour the surface by the mean of the --color-by quantity over each vertex's edges");
  add_color_options(command, args->colors);
  add_guide_options(command, args->guides);

  command->callback([args, views, size] {
    viewer::image_format_of(args->output);  // an unknown extension is refused before rendering
    viewer::OffscreenRenderOptions options;
    try {
      options.views = viewer::parse_view_list(args->views);
      viewer::parse_size(args->size, options.width, options.height);
    } catch (const std::invalid_argument& error) {
      throw InputError("command line", "--views/--size", error.what(), "see voussoir render --help");
    }
    options.decorations = !args->no_labels;
    options.display.surface_colored_by_force_density = args->color_surface;
    options.display.colors = args->colors.options();
    options.display.guides = args->guides;
    Scene scene = read_scene(args->input);
    const viewer::SceneOnLoad on_load = viewer::prepare_scene_for_display(scene, args->input);
    if (views->count() == 0) {
      options.views = viewer::default_view_kinds(scene);
      // Without --size every pane keeps the width it has in the three-view picture.
      if (size->count() == 0) options.width = options.width * int(options.views.size()) / 3;
    }
    const viewer::SceneGeometry geometry = viewer::build_scene_geometry(scene, args->input);
    for (const viewer::EmptyView& empty :
         viewer::require_something_to_draw(geometry, options.views, views->count() ? "--views " + args->views : "vertices"))
      std::cerr << "render: " << empty.title << ": " << empty.advice << "\n";
    const viewer::OffscreenImage image = viewer::render_scene_offscreen(geometry, options);
    viewer::write_image(args->output, image.width, image.height, image.rgba);
    std::cout << "render: " << options.views.size() << " views, " << image.width << "x" << image.height
              << viewer::scene_on_load_note(on_load) << "\n"
              << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
