#pragma once
// The `voussoir` subcommands. Each lives in app/cli/command_<name>.cpp and
// adds itself to the CLI11 app; its callback does the work and throws
// InputError / NumericalFailure, which main() turns into exit codes.

#include <CLI/CLI.hpp>

namespace voussoir::cli {

void add_equilibrium_command(CLI::App& app);

}  // namespace voussoir::cli
