#pragma once
// The `voussoir` subcommands. Each lives in app/cli/command_<name>.cpp and
// adds itself to the CLI11 app; its callback does the work and throws
// InputError / NumericalFailure, which main() turns into exit codes.

#include <CLI/CLI.hpp>

namespace voussoir::cli {

void add_equilibrium_command(CLI::App& app);
void add_smooth_command(CLI::App& app);
void add_remesh_command(CLI::App& app);
void add_edit_command(CLI::App& app);
void add_bestfit_command(CLI::App& app);
void add_form_diagram_command(CLI::App& app);
void add_from_weights_command(CLI::App& app);
void add_fit_weights_command(CLI::App& app);
void add_weights_from_reciprocal_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_view_command(CLI::App& app);
void add_blocks_command(CLI::App& app);
void add_stand_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_horizontal_command(CLI::App& app);
void add_vertical_command(CLI::App& app);
void add_import_compas_command(CLI::App& app);
void add_export_compas_command(CLI::App& app);
void add_pattern_command(CLI::App& app);

}  // namespace voussoir::cli
