// voussoir export-compas SCENE.json -o FORM.json: a scene as a COMPAS form diagram.

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "core/compas/compas_force_export.h"
#include "core/compas/compas_form_export.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_export_compas_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, force;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand("export-compas", "Write a scene as a COMPAS 2 FormDiagram JSON file");
  command->footer(
      "Writes the JSON compas.json_dump writes for a compas_tna FormDiagram (compas.json_load reads it): vertices "
      "as x, y, z, supports as is_support, loads as pz, faces, every face side as an edge with _is_edge and q. "
      "A scene imported with import-compas gets its keys, unloaded faces and attributes back. --force also writes "
      "the scene's force_diagram as a compas_tna ForceDiagram keyed by the form's faces. See docs/compas.md.");
  command->add_option("input", args->input, "Scene file (docs/scene-format.md)")->required()->check(InputFile);
  command->add_option("-o,--output", args->output, "Output COMPAS JSON file (written atomically)")->required();
  command->add_option("--force", args->force,
                      "Also write the scene's force_diagram as a COMPAS ForceDiagram JSON file (written atomically)");
  command->callback([args] {
    const Scene scene = read_scene(args->input);
    CompasExportSummary summary;
    CompasForceExportSummary force;
    if (args->force.empty())
      write_compas_form_diagram(scene, args->output, &summary);
    else
      write_compas_form_and_force(scene, args->input, args->output, args->force, &summary, &force);
    std::cout << "export-compas: " << summary.vertices << " vertices, " << summary.edges << " edges, "
              << summary.non_edges << " sides with _is_edge false, " << summary.faces << " loaded faces, "
              << summary.other_faces << " other faces (" << summary.tree_faces << " around edges on no face); "
              << (summary.kept_record ? "COMPAS keys and attributes from the scene's \"compas\" field"
                                      : "keys are the scene's indices")
              << "\n"
              << "wrote " << args->output << "\n";
    if (!args->force.empty())
      std::cout << "export-compas: force diagram of " << force.vertices << " vertices, " << force.edges << " edges, "
                << force.faces << " faces; " << force.boundary_faces
                << " unloaded faces added to the form outside open edges; largest angle to the form "
                << force.max_angle_deg << " degrees\n"
                << "wrote " << args->force << "\n";
  });
}

}  // namespace voussoir::cli
