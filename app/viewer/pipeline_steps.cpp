#include "app/viewer/pipeline_steps.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/bestfit/scene_bestfit.h"
#include "core/input_error.h"
#include "core/blocks/scene_blocks.h"
#include "core/remeshing/scene_form_diagram.h"
#include "core/power/scene_from_weights.h"
#include "core/power/scene_fit_weights.h"
#include "core/processing/processing_scene.h"
#include "core/scene_equilibrium.h"
#include "core/stability/scene_stability.h"
#include "core/tna/scene_horizontal.h"
#include "core/tna/scene_vertical.h"

namespace voussoir::viewer {

namespace {

const std::pair<const char*, PipelineStep> kStepNames[] = {
    {"equilibrium", PipelineStep::Equilibrium}, {"horizontal", PipelineStep::Horizontal},
    {"vertical", PipelineStep::Vertical},       {"from-weights", PipelineStep::FromWeights},
    {"fit-weights", PipelineStep::FitWeights},
    {"form-diagram", PipelineStep::FormDiagram}, {"bestfit", PipelineStep::BestFit},
    {"smooth", PipelineStep::Smoothing},         {"remesh", PipelineStep::Remeshing},
    {"blocks", PipelineStep::Blocks},            {"stand", PipelineStep::Stand},
    {"simulate", PipelineStep::Simulate}};

double finite_value(const std::string& name, const std::string& text) {
  size_t used = 0;
  double value = NAN;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value))
    throw std::invalid_argument(name + " must be a finite number, not \"" + text + "\"");
  return value;
}

// The CLI's --self-weight defaults; RHO checked as the CLI checks it.
SelfWeightOptions self_weight_options(double density, const std::string& source, const char* step,
                                      ProgressCallback progress) {
  if (!(density > 0))
    throw InputError(source, std::string(step) + " self-weight", "RHO must be positive",
                     "give the density (with the scene's \"thickness\"; without, the weight per unit of "
                     "surface area, thickness times density), e.g. 1");
  SelfWeightOptions options;
  options.progress = std::move(progress);
  options.density = density;
  return options;
}

// The panel's best-fit method and load measure, parsed once here.
DescentMethod bestfit_method_parameter(const std::string& name, const std::string& source) {
  const std::optional<DescentMethod> method = parse_descent_method(name);
  if (!method)
    throw InputError(source, "bestfit method \"" + name + "\"", "is not a best-fit method",
                     std::string("pick one of ") + descent_method_choices());
  return *method;
}

AreaMeasure bestfit_measure_parameter(const std::string& name, const std::string& source) {
  if (name != "surface" && name != "plan")
    throw InputError(source, "bestfit measure \"" + name + "\"", "is not a load measure",
                     "pick \"surface\" or \"plan\"");
  return name == "plan" ? AreaMeasure::Plan : AreaMeasure::Surface;
}

}  // namespace

std::optional<PipelineStep> pipeline_step_named(const std::string& name) {
  for (const auto& [step_name, step] : kStepNames)
    if (name == step_name) return step;
  return std::nullopt;
}

std::vector<std::string> pipeline_step_names() {
  std::vector<std::string> names;
  for (const auto& entry : kStepNames) names.push_back(entry.first);
  return names;
}

void set_pipeline_parameter(PipelineParameters& p, const std::string& assignment) {
  const size_t equals = assignment.find('=');
  const std::string name = assignment.substr(0, equals);
  if (equals == std::string::npos)
    throw std::invalid_argument("\"" + assignment + "\" is not NAME=VALUE, e.g. vertical.zmax=2");
  const std::string text = assignment.substr(equals + 1);
  if (name == "horizontal.alpha") {
    p.horizontal_alpha = finite_value(name, text);
  } else if (name == "horizontal.tolerance-deg") {
    p.horizontal_tolerance_deg = finite_value(name, text);
  } else if (name == "horizontal.max-iterations") {
    const double value = finite_value(name, text);
    if (value < 1 || value > 1e9 || value != std::floor(value))
      throw std::invalid_argument(name + " must be a whole number from 1, not " + text);
    p.horizontal_max_iterations = static_cast<int>(value);
  } else if (name == "horizontal.relax-openings") {
    p.relax_openings_sag = finite_value(name, text);
    p.relax_openings = true;
  } else if (name == "vertical.zmax") {
    p.vertical_zmax = finite_value(name, text);
    p.vertical_to_zmax = true;
  } else if (name == "vertical.scale") {
    p.vertical_scale = finite_value(name, text);
    p.vertical_to_zmax = false;
  } else if (name == "vertical.self-weight") {
    p.vertical_self_weight = finite_value(name, text);
  } else if (name == "equilibrium.self-weight") {
    p.equilibrium_self_weight = finite_value(name, text);
  } else {
    throw std::invalid_argument("unknown step parameter \"" + name +
                                "\"; the parameters are horizontal.alpha, horizontal.tolerance-deg, "
                                "horizontal.max-iterations, horizontal.relax-openings, vertical.zmax, "
                                "vertical.scale, vertical.self-weight, equilibrium.self-weight");
  }
}

std::string pipeline_step_label(PipelineStep step) {
  switch (step) {
    case PipelineStep::Equilibrium: return "equilibrium";
    case PipelineStep::Horizontal: return "horizontal equilibrium";
    case PipelineStep::Vertical: return "vertical equilibrium";
    case PipelineStep::FromWeights: return "from-weights";
    case PipelineStep::FitWeights: return "fit-weights";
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
      return [parameters, source](const Scene& input, BackgroundJob::State& state) {
        SceneEquilibriumOptions options;
        options.uniform_force_density = parameters.uniform_force_density;
        options.load_density = parameters.load_density;
        if (parameters.equilibrium_self_weight) {
          options.self_weight =
              self_weight_options(*parameters.equilibrium_self_weight, source, "equilibrium", state.callback());
        }
        Scene out = input;
        solve_scene_equilibrium(out, source, options);
        return out;
      };
    case PipelineStep::Horizontal:
      return [parameters, source](const Scene& input, BackgroundJob::State& state) {
        SceneHorizontalOptions options;
        options.horizontal.alpha = parameters.horizontal_alpha;
        options.horizontal.tolerance_deg = parameters.horizontal_tolerance_deg;
        options.horizontal.max_iterations = std::max(1, parameters.horizontal_max_iterations);
        options.horizontal.progress = state.callback();
        if (parameters.relax_openings) options.relax_openings_sag = parameters.relax_openings_sag;
        Scene out = input;
        solve_scene_horizontal(out, source, options);
        return out;
      };
    case PipelineStep::Vertical:
      return [parameters, source](const Scene& input, BackgroundJob::State& state) {
        SceneVerticalOptions options;
        if (parameters.vertical_to_zmax) options.zmax = parameters.vertical_zmax;
        else options.scale = parameters.vertical_scale;
        if (parameters.vertical_self_weight) {
          options.self_weight =
              self_weight_options(*parameters.vertical_self_weight, source, "vertical", state.callback());
        }
        Scene out = input;
        solve_scene_vertical(out, source, options);
        return out;
      };
    case PipelineStep::FromWeights:
      return [source](const Scene& input, BackgroundJob::State&) {
        Scene out = input;
        solve_scene_from_weights(out, source);
        return out;
      };
    case PipelineStep::FitWeights:
      return [source](const Scene& input, BackgroundJob::State&) {
        Scene out = input;
        fit_scene_weights(out, source);
        return out;
      };
    case PipelineStep::FormDiagram:
      return [parameters, source](const Scene& input, BackgroundJob::State&) {
        SceneFormDiagramOverrides overrides;
        overrides.pattern = parameters.form_pattern;
        overrides.heuristics = parameters.form_heuristics;
        overrides.target_vertices = std::max(4, parameters.form_target_vertices);
        overrides.supported_edge_weight = parameters.form_supported_edge_weight;
        overrides.anticlastic_threshold = parameters.form_anticlastic_threshold;
        Scene out = input;
        solve_scene_form_diagram(out, source, overrides);
        return out;
      };
    case PipelineStep::BestFit:
      return [parameters, source](const Scene& input, BackgroundJob::State& state) {
        SceneBestFitOverrides overrides;
        if (!parameters.bestfit_method.empty()) overrides.method = bestfit_method_parameter(parameters.bestfit_method, source);
        if (parameters.bestfit_max_iterations > 0) overrides.max_iterations = parameters.bestfit_max_iterations;
        if (parameters.bestfit_spacing > 0) overrides.spacing = parameters.bestfit_spacing;
        if (!parameters.bestfit_measure.empty()) overrides.measure = bestfit_measure_parameter(parameters.bestfit_measure, source);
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
