#include "app/viewer/pipeline_steps.h"

#include <algorithm>
#include <stdexcept>

#include "core/bestfit/scene_bestfit.h"
#include "core/blocks/scene_blocks.h"
#include "core/remeshing/scene_form_diagram.h"
#include "core/power/mesh_from_weights.h"
#include "core/processing/processing_scene.h"
#include "core/scene_equilibrium.h"
#include "core/stability/scene_stability.h"

namespace voussoir::viewer {

std::optional<PipelineStep> pipeline_step_named(const std::string& name) {
  if (name == "equilibrium") return PipelineStep::Equilibrium;
  if (name == "from-weights") return PipelineStep::FromWeights;
  if (name == "form-diagram") return PipelineStep::FormDiagram;
  if (name == "bestfit") return PipelineStep::BestFit;
  if (name == "smooth") return PipelineStep::Smoothing;
  if (name == "remesh") return PipelineStep::Remeshing;
  if (name == "blocks") return PipelineStep::Blocks;
  if (name == "stand") return PipelineStep::Stand;
  if (name == "simulate") return PipelineStep::Simulate;
  return std::nullopt;
}

std::string pipeline_step_label(PipelineStep step) {
  switch (step) {
    case PipelineStep::Equilibrium: return "equilibrium";
    case PipelineStep::FromWeights: return "from-weights";
    case PipelineStep::FormDiagram: return "form diagram";
    case PipelineStep::BestFit: return "best-fit";
    case PipelineStep::Smoothing: return "smoothing";
    case PipelineStep::Remeshing: return "remeshing";
    case PipelineStep::Blocks: return "blocks";
    case PipelineStep::Stand: return "does it stand?";
    case PipelineStep::Simulate: return "simulation";
  }
  return "step";
}

BackgroundJob::Work pipeline_step_work(PipelineStep step, const PipelineParameters& parameters,
                                       const std::string& source,
                                       std::shared_ptr<RigidBodySimulationResult> motion) {
  switch (step) {
    case PipelineStep::Equilibrium:
      return [parameters, source](const Scene& input, BackgroundJob::State&) {
        SceneEquilibriumOptions options;
        options.uniform_force_density = parameters.uniform_force_density;
        options.load_density = parameters.load_density;
        Scene out = input;
        solve_scene_equilibrium(out, source, options);
        return out;
      };
    case PipelineStep::FromWeights:
      return [source](const Scene& input, BackgroundJob::State&) {
        Scene out = input;
        MeshFromWeightsOptions options;
        options.source = source;
        const MeshFromWeightsResult result = mesh_from_weights(out, options);
        if (!result.success) throw std::runtime_error(result.message);
        store_mesh_from_weights(result, out);
        return out;
      };
    case PipelineStep::FormDiagram:
      return [parameters, source](const Scene& input, BackgroundJob::State&) {
        SceneFormDiagramOverrides overrides;
        overrides.pattern = parse_form_diagram_pattern(parameters.form_pattern, "pattern");
        overrides.heuristics = parse_field_heuristics(parameters.form_heuristics, "heuristics");
        overrides.target_vertices = std::max(4, parameters.form_target_vertices);
        Scene out = input;
        solve_scene_form_diagram(out, source, overrides);
        return out;
      };
    case PipelineStep::BestFit:
      return [parameters, source](const Scene& input, BackgroundJob::State& state) {
        SceneBestFitOverrides overrides;
        if (!parameters.bestfit_method.empty()) overrides.method = parameters.bestfit_method;
        if (parameters.bestfit_max_iterations > 0) overrides.max_iterations = parameters.bestfit_max_iterations;
        if (parameters.bestfit_spacing > 0) overrides.spacing = parameters.bestfit_spacing;
        if (!parameters.bestfit_measure.empty()) overrides.measure = parameters.bestfit_measure;
        overrides.progress = state.callback();
        Scene out = input;
        const BestFitResult result = solve_scene_bestfit_with_form_diagram(out, source, overrides);
        if (!result.success) throw std::runtime_error(result.message);
        return out;
      };
    case PipelineStep::Smoothing:
      return [parameters, source](const Scene& input, BackgroundJob::State& state) {
        CimcSmoothingOptions options;
        options.max_iterations = std::max(1, parameters.smoothing_iterations);
        options.progress = state.callback();
        Scene out = input;
        smooth_scene(out, options, false, source);  // not converging is in the scene's report, as the CLI writes it
        return out;
      };
    case PipelineStep::Remeshing:
      return [parameters, source](const Scene& input, BackgroundJob::State& state) {
        StressPotentialRemeshingOptions options;
        options.max_iterations = std::max(1, parameters.remeshing_iterations);
        options.subdivision_levels = parameters.subdivision_levels;
        options.progress = state.callback();
        Scene out = input;
        remesh_scene(out, options, source);
        return out;
      };
    case PipelineStep::Blocks:
      return [parameters, source](const Scene& input, BackgroundJob::State&) {
        SceneBlocksOptions options;
        options.thickness = parameters.block_thickness;
        options.block_size = parameters.block_size;
        options.pattern = parameters.block_pattern;
        options.density = parameters.block_density;
        Scene out = input;
        blocks_scene(out, options, source);
        return out;
      };
    case PipelineStep::Stand:
      return [parameters, source](const Scene& input, BackgroundJob::State&) {
        StandSceneOptions options;
        options.equilibrium.friction = parameters.stand_friction;
        const int block = parameters.stand_load_block;
        if (input.blocks && block >= 0 && block < static_cast<int>(input.blocks->blocks.size())) {
          PointLoad load;
          load.block = block;
          load.force = Eigen::Vector3d(0, 0, -parameters.stand_load_weights * input.blocks->blocks[block].mass *
                                                 options.equilibrium.gravity);
          options.load = load;
        }
        Scene out = input;
        stand_scene(out, options, source);
        return out;
      };
    case PipelineStep::Simulate:
      if (!motion) throw std::logic_error("the simulation step needs somewhere to put the motion");
      return [parameters, source, motion](const Scene& input, BackgroundJob::State&) {
        RigidBodySimulationOptions options;
        options.friction = parameters.stand_friction;
        options.max_seconds = parameters.simulate_seconds;
        *motion = simulate_scene(input, options, source);
        return input;
      };
  }
  throw std::logic_error("unknown pipeline step");
}

std::vector<BlockPose> block_poses_at(const RigidBodySimulationResult& motion, double time) {
  if (motion.times.empty() || motion.displacements.size() != motion.times.size() ||
      motion.rotations.size() != motion.times.size())
    return {};
  const auto after = std::upper_bound(motion.times.begin(), motion.times.end(), time);
  const size_t frame = after == motion.times.begin() ? 0 : static_cast<size_t>(after - motion.times.begin()) - 1;
  const Eigen::MatrixX3d& displacement = motion.displacements[frame];
  const std::vector<Eigen::Quaterniond>& rotation = motion.rotations[frame];
  std::vector<BlockPose> poses(static_cast<size_t>(displacement.rows()));
  for (Eigen::Index b = 0; b < displacement.rows(); ++b) {
    poses[b].displacement = displacement.row(b).transpose();
    if (static_cast<size_t>(b) < rotation.size()) poses[b].rotation = rotation[b];
  }
  return poses;
}

}  // namespace voussoir::viewer
