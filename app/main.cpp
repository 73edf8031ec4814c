// voussoir: the command-line entry point. Subcommands are in app/cli/.
// Exit codes: 0 success, 1 usage error, 2 bad input, 3 numerical failure,
// 4 internal error, 130 interrupted (Ctrl+C), 143 terminated (SIGTERM).

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string_view>

#include "app/cli/commands.h"
#include "app/cli/process_heap.h"
#include "core/input_error.h"
#include "core/interruptions.h"

int main(int argc, char** argv) {
  // Fewer page faults on large files (app/cli/process_heap.h); not for the
  // viewer, a long-running process that should give memory back.
  if (argc < 2 || std::string_view(argv[1]) != "view") voussoir::cli::prepare_process_heap();
  // Ctrl+C: a message and exit 130, outputs whole or absent (core/interruptions.h).
  voussoir::install_interrupt_handlers("voussoir");
  CLI::App app{
      "Voussoir: design masonry that stands in pure compression. Thrust networks, their force "
      "diagrams and power-diagram parameterisation (Liu et al. 2013; Panozzo et al. 2013)."};
  app.name("voussoir");
  app.set_version_flag("-V,--version", std::string("voussoir ") + VOUSSOIR_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'voussoir COMMAND --help' for a command's options. File formats: docs/scene-format.md.");
  voussoir::cli::add_equilibrium_command(app);
  voussoir::cli::add_smooth_command(app);
  voussoir::cli::add_remesh_command(app);
  voussoir::cli::add_edit_command(app);
  voussoir::cli::add_form_diagram_command(app);
  voussoir::cli::add_bestfit_command(app);
  voussoir::cli::add_render_command(app);
  voussoir::cli::add_export_command(app);
  voussoir::cli::add_view_command(app);
  voussoir::cli::add_from_weights_command(app);
  voussoir::cli::add_fit_weights_command(app);
  voussoir::cli::add_weights_from_reciprocal_command(app);
  voussoir::cli::add_blocks_command(app);
  voussoir::cli::add_stand_command(app);
  voussoir::cli::add_simulate_command(app);
  voussoir::cli::add_horizontal_command(app);
  voussoir::cli::add_vertical_command(app);
  voussoir::cli::add_import_compas_command(app);
  voussoir::cli::add_export_compas_command(app);
  voussoir::cli::add_pattern_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 1;
  } catch (const voussoir::InputError& error) {
    std::cerr << "voussoir: error: " << error.what() << "\n";
    return 2;
  } catch (const voussoir::NumericalFailure& error) {
    std::cerr << "voussoir: numerical failure: " << error.what() << "\n";
    return 3;
  } catch (const std::exception& error) {
    std::cerr << "voussoir: internal error: " << error.what() << "\n";
    return 4;
  }
  return 0;
}
