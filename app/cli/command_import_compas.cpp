// voussoir import-compas FORM.json -o SCENE.json: a COMPAS form diagram as a scene.

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "core/compas/compas_force_import.h"
#include "core/compas/compas_form_import.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_import_compas_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, force;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand("import-compas", "Read a COMPAS 2 FormDiagram JSON file as a scene");
  command->footer(
      "Reads what compas.json_dump writes for a compas_tna FormDiagram (or a COMPAS Mesh): x, y, z, is_support, "
      "pz as loads (positive downward), faces with _is_loaded, edges with _is_edge and q as force densities. "
      "Keys, unloaded faces and other attributes are kept in the scene's \"compas\" field for export-compas. "
      "--force reads the form's compas_tna ForceDiagram into the scene's force_diagram. See docs/compas.md.");
  command->add_option("input", args->input, "COMPAS FormDiagram JSON file")->required()->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--force", args->force, "COMPAS ForceDiagram JSON file of this form diagram")
      ->check(InputFile);
  command->callback([args] {
    CompasImportSummary summary;
    Scene scene = read_compas_form_diagram(args->input, &summary);
    CompasForceImportSummary force;
    if (!args->force.empty()) scene.force_diagram = read_compas_force_diagram(scene, args->force, &force);
    write_scene(scene, args->output);
    std::cout << "import-compas: " << summary.vertices << " vertices, " << summary.edges << " edges ("
              << summary.non_edges << " face sides with _is_edge false left out), " << summary.faces
              << " loaded faces, " << summary.other_faces << " other faces kept for export, " << summary.supports
              << " supports" << (summary.reversed ? "; faces ran clockwise and were reversed" : "") << "\n";
    if (!args->force.empty())
      std::cout << "import-compas: force diagram of " << force.vertices << " vertices, " << force.edges
                << " edges; largest angle to the form " << force.max_angle_deg << " degrees\n";
    std::cout << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
