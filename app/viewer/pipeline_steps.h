#pragma once
// The pipeline steps the viewer runs on its worker thread (GL-free): each
// takes the scene being edited and returns the new one, reporting progress
// and honouring Cancel through the job's callback (core/progress.h). The
// panel (viewer_panels.cpp) edits the parameters; `voussoir view --run-step`
// starts one on load.

#include <optional>
#include <string>

#include "app/viewer/background_job.h"

namespace voussoir::viewer {

enum class PipelineStep { Equilibrium, FromWeights, FormDiagram, BestFit, Smoothing, Remeshing, Blocks };

struct PipelineParameters {
  // Equilibrium (core/scene_equilibrium.h): unset keeps the scene's own.
  std::optional<double> uniform_force_density, load_density;
  // Form diagram (Panozzo Sec. 4; core/remeshing/scene_form_diagram.h).
  std::string form_pattern = "force-flow";  // or "lattice"
  std::string form_heuristics = "all";      // "none", "open-edges" or "all"
  int form_target_vertices = 500;
  // Best-fit (Panozzo Sec. 5; core/bestfit/scene_bestfit.h): 0 / empty keep the file's.
  std::string bestfit_method;  // "", "lbfgs", "gauss-newton", "gradient-descent", "ceres"
  int bestfit_max_iterations = 0;
  double bestfit_spacing = 0;
  std::string bestfit_measure;  // "", or the load area on the "surface" or in "plan"
  // Blocks (Panozzo Sec. 6; core/blocks/scene_blocks.h).
  double block_thickness = 0.05;
  double block_size = 0;                    // 0: about 500 vertices in Q
  std::string block_pattern = "staggered";  // or "quads"
  double block_density = 1;
  // CIMC smoothing (Liu Sec. 4.2) and remeshing (Sec. 4.3).
  int smoothing_iterations = 35;
  int remeshing_iterations = 300;
  int subdivision_levels = 2;
};

// "equilibrium", "from-weights", "form-diagram", "bestfit", "smooth", "remesh", "blocks".
std::optional<PipelineStep> pipeline_step_named(const std::string& name);
std::string pipeline_step_label(PipelineStep step);

// The work of one step; `source` names the scene in error messages. The
// work throws with the solver's message when the step fails.
BackgroundJob::Work pipeline_step_work(PipelineStep step, const PipelineParameters& parameters,
                                       const std::string& source);

}  // namespace voussoir::viewer
