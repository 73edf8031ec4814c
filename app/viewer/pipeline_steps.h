#pragma once
// The pipeline steps the viewer runs on its worker thread (GL-free): each
// takes the scene being edited and returns the new one, reporting progress
// and honouring Cancel through the job's callback (core/progress.h). The
// panel (viewer_panels.cpp) edits the parameters; `voussoir view --run-step`
// starts one on load.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/background_job.h"
#include "app/viewer/block_geometry.h"
#include "core/blocks/scene_blocks.h"
#include "core/fields/force_flow_constraints.h"
#include "core/remeshing/scene_form_diagram.h"
#include "core/stability/rigid_body_simulation.h"

namespace voussoir::viewer {

enum class PipelineStep {
  Equilibrium, Horizontal, Vertical, FromWeights, FitWeights, FormDiagram, BestFit, Smoothing, Remeshing, Blocks, Stand,
  Simulate
};

struct PipelineParameters {
  // Equilibrium (core/scene_equilibrium.h): unset keeps the scene's own.
  std::optional<double> uniform_force_density, load_density;
  std::optional<double> equilibrium_self_weight;  // RHO: loads that follow the surface (core/self_weight_equilibrium.h)
  // Horizontal equilibrium (RhinoVAULT / COMPAS TNA; core/tna/scene_horizontal.h), as `voussoir horizontal`.
  double horizontal_alpha = 100;  // 0-100, COMPAS's alpha
  double horizontal_tolerance_deg = 0.01;
  int horizontal_max_iterations = 20000;
  bool relax_openings = false;    // first let unsupported openings sag inward by this fraction of their chord
  double relax_openings_sag = 0.1;
  // Vertical equilibrium to a height (core/tna/scene_vertical.h), as `voussoir vertical`.
  bool vertical_to_zmax = true;   // the scale that puts the highest unsupported vertex at zmax; else times scale
  double vertical_zmax = 1;
  double vertical_scale = 1;
  std::optional<double> vertical_self_weight;  // RHO
  // Form diagram (Panozzo Sec. 4; core/remeshing/scene_form_diagram.h).
  FormDiagramPattern form_pattern = FormDiagramPattern::ForceFlow;
  FieldHeuristics form_heuristics = FieldHeuristics::All;
  int form_target_vertices = 500;
  // With FieldHeuristics::All; empty: the file's bestfit.domain value or the default.
  std::optional<double> form_supported_edge_weight, form_anticlastic_threshold;
  // Best-fit (Panozzo Sec. 5; core/bestfit/scene_bestfit.h): 0 / empty keep the file's.
  std::string bestfit_method;  // "", "lbfgs", "gauss-newton", "gradient-descent", "ceres"
  int bestfit_max_iterations = 0;
  double bestfit_spacing = 0;
  std::string bestfit_measure;  // "", or the load area on the "surface" or in "plan"
  // Blocks (Panozzo Sec. 6; core/blocks/scene_blocks.h).
  double block_thickness = 0.05;
  double block_size = 0;                    // 0: about 500 vertices in Q
  BlockPatternKind block_pattern = BlockPatternKind::Staggered;
  double block_density = 1;
  // Does it stand? (core/stability/scene_stability.h): friction coefficient,
  // and a point load of stand_load_weights times the block's own weight,
  // downwards at its centroid, on block stand_load_block (-1: none).
  double stand_friction = 0.7;
  int stand_load_block = -1;
  double stand_load_weights = 1;
  double simulate_seconds = 3;
  // CIMC smoothing (Liu Sec. 4.2) and remeshing (Sec. 4.3).
  int smoothing_iterations = 35;
  int remeshing_iterations = 300;
  int subdivision_levels = 2;
};

// "equilibrium", "horizontal", "vertical", "from-weights", "fit-weights", "form-diagram", "bestfit",
// "smooth", "remesh", "blocks", "stand", "simulate" (pipeline_step_names() lists them). fit-weights is
// core/power/scene_fit_weights.h: weights for a mesh in equilibrium (a best-fit result), so that the
// weights' power circles can be dragged.
std::optional<PipelineStep> pipeline_step_named(const std::string& name);
std::vector<std::string> pipeline_step_names();
std::string pipeline_step_label(PipelineStep step);

// Sets one parameter from NAME=VALUE (`voussoir view --step-parameter`):
// horizontal.alpha, horizontal.tolerance-deg, horizontal.max-iterations,
// horizontal.relax-openings (the sag; turns relaxing on), vertical.zmax,
// vertical.scale (each picks its mode), vertical.self-weight and
// equilibrium.self-weight (RHO). Throws std::invalid_argument naming the
// parameter when the name is unknown or the value is not a finite number;
// the range checks are the steps' own (InputError when they run).
void set_pipeline_parameter(PipelineParameters& parameters, const std::string& assignment);

// The work of one step; `source` names the scene in error messages. The
// work throws with the solver's message when the step fails. Simulate leaves
// the scene as it is and writes the motion into `motion` (required then).
BackgroundJob::Work pipeline_step_work(PipelineStep step, const PipelineParameters& parameters,
                                       const std::string& source,
                                       std::shared_ptr<RigidBodySimulationResult> motion = nullptr);

// The blocks' poses at `time` (s) of a simulation: the last recorded frame at
// or before it (the first before the start, the last after the end). Empty
// when the motion has no frame.
std::vector<BlockPose> block_poses_at(const RigidBodySimulationResult& motion, double time);

}  // namespace voussoir::viewer
