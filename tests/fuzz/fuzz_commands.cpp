// libFuzzer harness: the commands' option parsing and scene jobs
// (app/cli/command_*.cpp) on small inputs, decoded as tests/fuzz/command_input.h
// says. Each run either succeeds or throws a usage error (CLI11), InputError
// or NumericalFailure, which main() turns into exit codes 1-3; anything else
// (another exception: exit 4's class; a crash; a sanitizer report) is a finding.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "app/cli/commands.h"
#include "core/input_error.h"
#include "tests/fuzz/command_input.h"

namespace {

namespace fs = std::filesystem;

void (*adder(const std::string& name))(CLI::App&) {
  using namespace voussoir::cli;
  static const std::map<std::string, void (*)(CLI::App&)> adders = {
      {"equilibrium", add_equilibrium_command},
      {"smooth", add_smooth_command},
      {"remesh", add_remesh_command},
      {"edit", add_edit_command},
      {"form-diagram", add_form_diagram_command},
      {"bestfit", add_bestfit_command},
      {"export", add_export_command},
      {"from-weights", add_from_weights_command},
      {"fit-weights", add_fit_weights_command},
      {"weights-from-reciprocal", add_weights_from_reciprocal_command},
      {"blocks", add_blocks_command},
      {"stand", add_stand_command},
      {"horizontal", add_horizontal_command},
      {"vertical", add_vertical_command},
      {"import-compas", add_import_compas_command},
      {"export-compas", add_export_compas_command},
      {"pattern", add_pattern_command},
  };
  return adders.at(name);
}

// A folder of this process's own for the input and the outputs.
struct Folder {
  std::string path;
  Folder() {
    path = (fs::temp_directory_path() / "voussoir-fuzz-commands-XXXXXX").string();
    if (!::mkdtemp(path.data())) std::abort();
  }
  ~Folder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The commands print tables and "wrote ..." lines; libFuzzer reports on stderr.
  if (!std::freopen("/dev/null", "w", stdout)) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Folder folder;
  const std::string input = folder.path + "/in.json";
  const voussoir::fuzz::DecodedInput decoded = voussoir::fuzz::decode_command_input(data, size, input, folder.path);
  if (!decoded.command) return -1;  // empty, or past the caps: kept out of the corpus
  std::ofstream(input, std::ios::binary) << decoded.scene;
  CLI::App app{"voussoir"};
  app.require_subcommand(1);
  adder(decoded.command->name)(app);
  std::vector<const char*> argv{"voussoir"};
  for (const std::string& word : decoded.words) argv.push_back(word.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::Error&) {
  } catch (const voussoir::InputError&) {
  } catch (const voussoir::NumericalFailure&) {
  }
  std::error_code ignored;
  for (const auto& entry : fs::directory_iterator(folder.path, ignored)) fs::remove_all(entry.path(), ignored);
  return 0;
}
