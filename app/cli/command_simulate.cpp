// voussoir simulate IN.json -o OUT.glb: the scene's blocks as rigid bodies
// (Bullet), their motion as an animated glTF 2.0 binary.

#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "app/cli/point_load_option.h"
#include "app/viewer/block_animation_gltf.h"
#include "core/option_error.h"
#include "core/scene_io.h"
#include "core/stability/scene_stability.h"

namespace voussoir::cli {

void add_simulate_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, load;
    int load_block = -1;
    RigidBodySimulationOptions options;
    bool quiet = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "simulate",
      "Simulate the scene's blocks as rigid bodies (Bullet, double precision; supports fixed, gravity, Coulomb "
      "friction) until they settle or --seconds, and write the motion as an animated glTF binary (one node "
      "block_0001... per block). Prints per block how far it moved and turned.");
  command->add_option("input", args->input, "Scene with blocks (written by `voussoir blocks`)")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output .glb (written atomically)")->required();
  command->add_option("--friction", args->options.friction, "Friction coefficient mu (> 0)")
      ->check(FiniteNumber)
      ->capture_default_str();
  command->add_option("--seconds", args->options.max_seconds, "Longest simulated time")
      ->check(FinitePositive)
      ->capture_default_str();
  command->add_option("--time-step", args->options.time_step, "Fixed step (s)")->check(FinitePositive)->capture_default_str();
  command->add_option("--load-block", args->load_block, "Index of the free block that carries a point load");
  command->add_option("--load", args->load, "The point load FX,FY,FZ (N) at that block's centroid, from the start");
  command->add_option("--load-factor", args->options.load_factor,
                      "Multiplies --load (as the factor `voussoir stand` reports for the same load)")
      ->check(FiniteNonNegative)
      ->capture_default_str();
  command->add_flag("-q,--quiet", args->quiet, "Do not print the per-block table");
  command->callback([args] {
    args->options.load = point_load_option(args->load_block, args->load);
    const Scene scene = read_scene(args->input);
    RigidBodySimulationResult result;
    try {
      result = simulate_scene(scene, args->options, args->input);
    } catch (const OptionError&) {
      throw;
    } catch (const InputError& error) {
      throw error.in(args->input);
    }
    viewer::write_block_animation_glb(*scene.blocks, result, args->output);
    if (!args->quiet) {
      std::printf("%6s %16s %14s %12s\n", "block", "displacement", "rotation deg", "hull excess");
      for (size_t b = 0; b < result.max_displacement.size(); ++b)
        std::printf("%6zu %16.4g %14.4g %12.2e\n", b, result.max_displacement[b], result.max_rotation[b] * 180 / M_PI,
                    result.hull_excess[b]);
    }
    std::printf(
        "simulate: %s: %d of %zu blocks moved more than 1%% of the thickness %g; %.2f s simulated in %d steps "
        "(%s), %.2f s wall (%.1fx real time)\n",
        result.stands ? "stands" : "falls", result.moved_blocks, result.max_displacement.size(), result.thickness,
        result.simulated_seconds, result.steps, result.settled ? "settled" : "time limit", result.wall_seconds,
        result.simulated_seconds / std::max(result.wall_seconds, 1e-9));
    std::printf("  largest displacement %g (%.3g of the thickness)\n", result.largest_displacement,
                result.largest_displacement / result.thickness);
    if (args->options.load) {
      const Eigen::Vector3d force = args->options.load_factor * args->options.load->force;
      std::printf("  point load (%g, %g, %g) N on block %d (%g x --load)\n", force.x(), force.y(), force.z(),
                  args->load_block, args->options.load_factor);
    }
    std::cout << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
