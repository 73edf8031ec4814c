#pragma once
// The --self-weight options of `equilibrium` and `vertical`: loads that
// follow the surface (core/self_weight_equilibrium.h, docs/tna.md).

#include <CLI/CLI.hpp>
#include <string>

#include "app/cli/option_checks.h"
#include "core/self_weight_equilibrium.h"

namespace voussoir::cli {

struct SelfWeightArguments {
  double density = 0, tolerance = 1e-9;
  int max_iterations = 500;
  std::string method = "newton";
  CLI::Option* option = nullptr;  // --self-weight

  bool given() const { return option && option->count() > 0; }
  SelfWeightOptions options(DualArea area_kind) const {
    SelfWeightOptions result;
    result.density = density;
    result.area_kind = area_kind;
    result.tolerance = tolerance;
    result.max_iterations = max_iterations;
    result.method = method == "plain" ? SelfWeightMethod::Plain : SelfWeightMethod::Newton;
    return result;
  }
};

// Adds --self-weight, --tolerance, --max-iterations, --self-weight-method;
// `arguments` must outlive the command (keep it in the callback's shared state).
inline CLI::Option* add_self_weight_options(CLI::App* command, SelfWeightArguments& arguments) {
  arguments.option = command->add_option("--self-weight", arguments.density,
                                         "Add RHO x thickness x the vertex dual area on the solved surface to the "
                                         "fixed loads (loads - self_weight_loads), iterated until loads and surface "
                                         "agree. With \"thickness\" RHO is the density; without, the weight per "
                                         "unit area (thickness x density)")
                         ->check(FinitePositive);
  command->add_option("--tolerance", arguments.tolerance,
                      "With --self-weight: largest load residual against the surface, relative")
      ->check(FinitePositive)
      ->capture_default_str();
  command->add_option("--max-iterations", arguments.max_iterations, "With --self-weight: most equilibrium solves")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--self-weight-method", arguments.method,
                      "With --self-weight: newton (Newton-Krylov, converges) or plain (F <- G(F), can cycle)")
      ->check(CLI::IsMember({"newton", "plain"}))
      ->capture_default_str();
  return arguments.option;
}

}  // namespace voussoir::cli
