// The text a best-fit result gives its caller (core/bestfit/bestfit.h): the
// figures a failure reached, and the warning for a descent that stopped
// without converging.

#include <cmath>
#include <sstream>
#include <string>

#include "core/bestfit/bestfit.h"

namespace voussoir {

std::string reached_figures(const BestFitResult& result) {
  std::ostringstream figures;
  if (result.angle_measured) figures << "reciprocal_max_angle_deg " << result.reciprocal_max_angle_deg << ", ";
  if (result.surface_measured) {
    figures << "hausdorff_normalized " << result.hausdorff_normalized << ", ";
    if (result.residual_measured) figures << "max_relative_residual " << result.max_relative_residual << ", ";
  }
  if (!result.angle_measured && !result.surface_measured) figures << "no figure measured yet: ";
  else if (!result.surface_measured) figures << "no surface yet, so no d_H: ";
  figures << result.iterations << " descent steps (" << stop_reason_name(result.stop_reason) << "), "
          << result.reciprocal_iterations << " least-squares reciprocal iterations";
  return figures.str();
}

std::string step_limit_summary(const BestFitResult& result) {
  if (result.stop_reason == StopReason::LoadsRanAway) {
    std::ostringstream line;
    line << "the loads ran away at descent step " << result.active_set.runaway_step << " (f under the surface's own "
         << "loads ";
    if (std::isfinite(result.active_set.runaway_energy)) line << result.active_set.runaway_energy;
    else line << "not computable: that state's solve failed";
    line << ", lowest " << result.active_set.best_energy << "): the fit is the state of step " << result.iterations
         << ", where f was lowest, not converged (stop_runaway_factor 0 turns this stop off)";
    return line.str();
  }
  std::ostringstream line;
  if (result.stop_reason == StopReason::StepLimit) {
    line << "stopped at the step limit after " << result.descent_steps << " descent steps, not converged";
    if (result.window_gain >= 0)
      line << " (f fell " << 100 * result.window_gain << " % over the last " << result.window_steps << " steps)";
  } else if (result.stop_reason == StopReason::RoseOverWindow) {
    line << "stopped after " << result.descent_steps << " descent steps, not converged: f rose "
         << -100 * result.window_gain << " % over the last " << result.window_steps << " steps";
  } else {
    return "";
  }
  if (result.iterations != result.descent_steps)
    line << "; the fit is the state of step " << result.iterations << ", where f under its own loads was lowest";
  if (result.stop_reason == StopReason::StepLimit) line << "; --max-iterations raises the limit";
  return line.str();
}

}  // namespace voussoir
