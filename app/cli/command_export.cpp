// voussoir export SCENE.json -o OUT.glb|OUT.gltf: the surface with its
// force-density colours, the form and force networks and the blocks (one node
// each) as glTF 2.0; --format stl|obj: every block as its own file, the
// assembly, and a CSV table of the blocks for fabrication (Panozzo Sec. 6).

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/viewer/block_export.h"
#include "app/viewer/edit_session.h"
#include "app/viewer/gltf_export.h"
#include "app/viewer/scene_geometry.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_export_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, format;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Export a scene as glTF 2.0 (.glb binary or .gltf with an embedded buffer): the 3D surface coloured by "
      "force density, the thrust network, the form diagram with the power diagram and circles, the force "
      "diagram as LINES, one node per view, and one node per block (block_0001, ...) with its centroid, mass "
      "and neighbours as extras. --format stl|obj writes every block as its own file, the assembly, and a CSV "
      "of the blocks (docs/viewer.md).");
  command->add_option("input", args->input, "Scene file (docs/scene-format.md)")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--output", args->output,
                      "Output .glb, .gltf, .stl or .obj file (written atomically; STL/OBJ add "
                      "OUT_block_0001.EXT ... and OUT_blocks.csv beside it)")
      ->required();
  command->add_option("--format", args->format, "glb, gltf, stl or obj (default: from the output's extension)")
      ->check(CLI::IsMember({"glb", "gltf", "stl", "obj"}));
  command->callback([args] {
    const std::string& out = args->output;
    const auto ends_with = [&](const std::string& suffix) {
      return out.size() >= suffix.size() && out.compare(out.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    std::string format = args->format;
    if (format.empty())
      for (const char* extension : {"glb", "gltf", "stl", "obj"})
        if (ends_with(std::string(".") + extension)) format = extension;
    if (format.empty())
      throw InputError("command line", "-o " + out, "the output must end in .glb, .gltf, .stl or .obj",
                       "name it OUT.glb, or give --format");
    if (!ends_with("." + format))
      throw InputError("command line", "-o " + out, "--format " + format + " writes a ." + format + " file",
                       "name the output OUT." + format);
    Scene scene = read_scene(args->input);
    viewer::complete_scene_from_weights(scene);  // weights-only input: show its mesh
    const viewer::SceneGeometry geometry = viewer::build_scene_geometry(scene);
    if (format == "stl" || format == "obj") {
      const auto written = viewer::write_block_files(
          geometry.blocks, format == "stl" ? viewer::BlockFileFormat::Stl : viewer::BlockFileFormat::Obj, out,
          args->input);
      std::cout << "export: " << geometry.blocks.num_blocks() << " blocks as " << format << ", "
                << written.size() << " files\n"
                << "wrote " << written.front() << ", " << written.back() << " and one file per block\n";
      return;
    }
    viewer::write_gltf(geometry, out);
    std::cout << "export: " << geometry.num_vertices() << " vertices, " << geometry.num_edges() << " edges, "
              << (geometry.has_force_diagram() ? "force diagram included" : "no force diagram") << ", "
              << geometry.blocks.num_blocks() << " blocks\n"
              << "wrote " << out << "\n";
  });
}

}  // namespace voussoir::cli
