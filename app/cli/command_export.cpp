// voussoir export SCENE.json -o OUT.glb|OUT.gltf: the surface with its
// force-density colours and the form and force networks as glTF 2.0.

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/viewer/edit_session.h"
#include "app/viewer/gltf_export.h"
#include "app/viewer/scene_geometry.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_export_command(CLI::App& app) {
  struct Arguments {
    std::string input, output;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Export a scene as glTF 2.0 (.glb binary or .gltf with an embedded buffer): the 3D surface coloured by "
      "force density, the thrust network, the form diagram with the power diagram and circles, and the force "
      "diagram as LINES, one node per view (docs/viewer.md).");
  command->add_option("input", args->input, "Scene file (docs/scene-format.md)")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--output", args->output, "Output .glb or .gltf file (written atomically)")->required();
  command->callback([args] {
    const std::string& out = args->output;
    const auto ends_with = [&](const std::string& suffix) {
      return out.size() >= suffix.size() && out.compare(out.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (!ends_with(".glb") && !ends_with(".gltf"))
      throw InputError("command line", "-o " + out, "the output must end in .glb or .gltf", "name it OUT.glb");
    Scene scene = read_scene(args->input);
    viewer::complete_scene_from_weights(scene);  // weights-only input: show its mesh
    const viewer::SceneGeometry geometry = viewer::build_scene_geometry(scene);
    viewer::write_gltf(geometry, out);
    std::cout << "export: " << geometry.num_vertices() << " vertices, " << geometry.num_edges() << " edges, "
              << (geometry.has_force_diagram() ? "force diagram included" : "no force diagram") << "\n"
              << "wrote " << out << "\n";
  });
}

}  // namespace voussoir::cli
