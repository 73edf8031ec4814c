// voussoir export SCENE.json -o OUT.glb|.gltf|.obj|.stl|.csv: the views as
// glTF 2.0 in the scene's coordinates (the surface with its thrust network,
// the form and force diagrams placed beside it, the blocks); the surface and
// its networks as OBJ or STL and the edges' force densities and forces as
// CSV; or, for a scene with blocks, every block as its own STL or OBJ file,
// the assembly and a CSV table of the blocks for fabrication (Panozzo Sec. 6).

#include <iostream>
#include <memory>

#include "app/cli/color_options.h"
#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "app/viewer/block_export.h"
#include "app/viewer/gltf_export.h"
#include "app/viewer/scene_geometry.h"
#include "app/viewer/scene_on_load.h"
#include "app/viewer/surface_export.h"
#include "app/viewer/view_builder.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir::cli {
namespace {

const char* const kFormats[] = {"glb", "gltf", "obj", "stl", "csv"};

// --format, or the output's extension; refused (exit 2) when neither names a format.
std::string export_format(const std::string& output, const std::string& format) {
  const auto ends_with = [&](const std::string& suffix) {
    return output.size() >= suffix.size() && output.compare(output.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  std::string chosen = format;
  if (chosen.empty())
    for (const char* extension : kFormats)
      if (ends_with(std::string(".") + extension)) chosen = extension;
  if (chosen.empty())
    throw InputError("command line", "-o " + output, "the output must end in .glb, .gltf, .obj, .stl or .csv",
                     "name it OUT.glb, or give --format");
  if (!ends_with("." + chosen))
    throw InputError("command line", "-o " + output, "--format " + chosen + " writes a ." + chosen + " file",
                     "name the output OUT." + chosen);
  return chosen;
}

}  // namespace

void add_export_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, format, content;
    bool tubes = false, color_surface = false;
    ColorArguments colors;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Export a scene in its own coordinates: glTF 2.0 (.glb binary or .gltf with an embedded buffer) with the 3D "
      "surface, the thrust network, the form and force diagrams placed beside it and one node per block; the "
      "surface as OBJ (with the networks as polylines) or STL; the edges' force densities and forces as CSV; or, "
      "for a scene with blocks, every block as STL or OBJ with a CSV of the blocks (docs/viewer.md).");
  command->add_option("input", args->input, "Scene file (docs/scene-format.md)")->required()->check(InputFile);
  command->add_option("-o,--output", args->output,
                      "Output .glb, .gltf, .obj, .stl or .csv file (written atomically; blocks as STL/OBJ add "
                      "OUT_block_0001.EXT ... and OUT_blocks.csv beside it)")
      ->required();
  command->add_option("--format", args->format, "glb, gltf, obj, stl or csv (default: from the output's extension)")
      ->check(CLI::IsMember({"glb", "gltf", "obj", "stl", "csv"}));
  command->add_option("--content", args->content,
                      "What OBJ and STL hold: surface, or blocks (default: blocks when the scene has them)")
      ->check(CLI::IsMember({"surface", "blocks"}));
  command->add_flag("--tubes", args->tubes,
                    "glTF: networks as tube meshes and supports as small solids, so they show in Blender and three.js");
  command->add_flag("--color-surface", args->color_surface,
                    "glTF: colour the surface by the mean of the --color-by quantity over each vertex's edges");
  add_color_options(command, args->colors, " (glTF only)");
  command->callback([args] {
    const std::string& out = args->output;
    const std::string format = export_format(out, args->format);
    const bool gltf = format == "glb" || format == "gltf";
    if (!gltf && (args->tubes || args->color_surface || args->colors.given()))
      throw InputError("command line", args->tubes ? "--tubes" : args->color_surface ? "--color-surface" : "--color-*",
                       "applies to glTF only", "export to OUT.glb or OUT.gltf, or leave the option out");
    const viewer::ColorOptions colors = args->colors.options();
    if (!args->content.empty() && format != "obj" && format != "stl")
      throw InputError("command line", "--content", "applies to OBJ and STL only", "leave it out");
    Scene scene = read_scene(args->input);
    viewer::prepare_scene_for_display(scene, args->input);
    const viewer::SceneGeometry geometry = viewer::build_scene_geometry(scene, args->input);
    const bool blocks = args->content == "blocks" || (args->content.empty() && geometry.has_blocks());
    if ((format == "stl" || format == "obj") && blocks) {
      const auto written = viewer::write_block_files(
          geometry.blocks, format == "stl" ? viewer::BlockFileFormat::Stl : viewer::BlockFileFormat::Obj, out,
          args->input);
      std::cout << "export: " << geometry.blocks.num_blocks() << " blocks as " << format << ", "
                << written.size() << " files\n"
                << "wrote " << written.front() << ", " << written.back() << " and one file per block\n";
      return;
    }
    if (!gltf) {
      viewer::write_surface_file(geometry,
                                 format == "obj"   ? viewer::SurfaceFileFormat::Obj
                                 : format == "stl" ? viewer::SurfaceFileFormat::Stl
                                                   : viewer::SurfaceFileFormat::Csv,
                                 out);
      std::cout << "export: " << geometry.num_vertices() << " vertices, " << geometry.num_faces() << " faces, "
                << geometry.num_edges() << " edges as " << format << "\n"
                << "wrote " << out << "\n";
      return;
    }
    viewer::require_something_to_draw(
        geometry, {viewer::ViewKind::Surface3D, viewer::ViewKind::Form, viewer::ViewKind::Force, viewer::ViewKind::Blocks},
        "vertices");
    viewer::GltfOptions options;
    options.tubes = args->tubes;
    options.surface_colored_by_force_density = args->color_surface;
    options.colors = colors;
    viewer::write_gltf(geometry, out, options);
    std::cout << "export: " << geometry.num_vertices() << " vertices, " << geometry.num_edges() << " edges, "
              << (geometry.has_force_diagram() ? "force diagram included" : "no force diagram") << ", "
              << geometry.blocks.num_blocks() << " blocks" << (geometry.bestfit_preview ? ", the target only (not fitted yet)" : "")
              << (args->tubes ? ", networks as tubes" : "") << "\n"
              << "wrote " << out << "\n";
  });
}

}  // namespace voussoir::cli
