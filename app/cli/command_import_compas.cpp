// voussoir import-compas FORM.json -o SCENE.json: a COMPAS form diagram as a scene.

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "core/compas/compas_form_import.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_import_compas_command(CLI::App& app) {
  struct Arguments {
    std::string input, output;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand("import-compas", "Read a COMPAS 2 FormDiagram JSON file as a scene");
  command->footer(
      "Reads what compas.json_dump writes for a compas_tna FormDiagram (or a COMPAS Mesh): x, y, z, is_support, "
      "pz as loads (positive downward), faces with _is_loaded, edges with _is_edge and q as force densities. "
      "Keys, unloaded faces and other attributes are kept in the scene's \"compas\" field for export-compas. "
      "See docs/compas.md.");
  command->add_option("input", args->input, "COMPAS FormDiagram JSON file")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->callback([args] {
    CompasImportSummary summary;
    const Scene scene = read_compas_form_diagram(args->input, &summary);
    write_scene(scene, args->output);
    std::cout << "import-compas: " << summary.vertices << " vertices, " << summary.edges << " edges ("
              << summary.non_edges << " face sides with _is_edge false left out), " << summary.faces
              << " loaded faces, " << summary.other_faces << " other faces kept for export, " << summary.supports
              << " supports" << (summary.reversed ? "; faces ran clockwise and were reversed" : "") << "\n"
              << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
