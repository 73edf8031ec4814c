// voussoir blocks IN.json -o OUT.json: stone blocks cut from the solved
// surface, in a staggered pattern (Panozzo et al. 2013 Sec. 6, Eq. 21).

#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "core/blocks/scene_blocks.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_blocks_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, quads = "remesh", pattern = "staggered";
    SceneBlocksOptions options;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "blocks",
      "Cut the solved surface into stone blocks (Panozzo et al. 2013 Sec. 6): a quad mesh of the surface that follows "
      "its force flow, at the block size, its edges across the orientation field removed in a staggered pattern "
      "(Panozzo Eq. 21, 2-colouring), "
      "each cell extruded by +-thickness/2 across the faces (along the vertex normals, scaled). Writes the scene with `blocks` (shared "
      "points, blocks, interfaces, volumes, masses, support flags) and report.blocks.");
  command->add_option("input", args->input, "Solved scene (from bestfit, from-weights or equilibrium)")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  // A thickness <= 0 is bad input (exit 2, said by the job), not a usage error.
  command->add_option("--thickness", args->options.thickness, "Shell thickness T (scene units, > 0)")
      ->check(FiniteNumber)
      ->capture_default_str();
  command->add_option("--quads", args->quads,
                      "Q: remesh (the surface remeshed along its cross field, the default) or form-diagram (its own "
                      "quads); a `quad_mesh` in the file is used as it is")
      ->check(CLI::IsMember({"remesh", "form-diagram"}))
      ->capture_default_str();
  command->add_option("--block-size", args->options.block_size,
                      "Block size H in plan: the edge length of Q when remeshing (0: about 500 vertices), or split "
                      "every quad of the form diagram into k x k, k = round(mean edge / H) (0: its own quads)")
      ->check(FiniteNonNegative)
      ->capture_default_str();
  command->add_option("--field-samples", args->options.field_samples,
                      "Samples of the plan mesh the cross field and the orientation field are computed on "
                      "(100-1000000)")
      ->capture_default_str();
  command->add_option("--pattern", args->pattern, "staggered (Fig. 10 right) or quads (Fig. 10 left)")
      ->check(CLI::IsMember({"staggered", "quads"}))
      ->capture_default_str();
  command->add_option("--density", args->options.density, "Weight per unit volume RHO (mass = RHO x volume)")
      ->check(FiniteNonNegative)
      ->capture_default_str();
  command->callback([args] {
    Scene scene = read_scene(args->input);
    args->options.quads = args->quads == "form-diagram" ? BlockQuadSource::FormDiagram : BlockQuadSource::Remesh;
    args->options.pattern = parse_block_pattern(args->pattern, args->input);
    const SceneBlocksResult result = blocks_scene(scene, args->options, args->input);
    write_scene(scene, args->output);
    const BlockValidation& v = result.validation;
    std::printf("blocks: %s pattern, %d quads of Q -> %d blocks, volume %.6g (shell %.6g, ratio %.5f), "
                "block volumes %.4g..%.4g, mass %.6g\n",
                to_string(args->options.pattern), result.quad_faces, v.num_blocks, v.total_volume, v.shell_volume,
                v.volume_ratio, v.min_volume, v.max_volume, v.total_mass);
    std::printf("blocks: max interface non-planarity %.3g, sliding chains %d", v.max_interface_nonplanarity,
                result.sliding_chains);
    if (args->options.pattern == BlockPatternKind::Staggered)
      std::printf(", colouring conflicts %d, removed edges %d", result.staggered.conflicts,
                  result.staggered.removed_edges);
    std::printf(", T_tess %.3f s (fields %.3f, Q %.3f, pattern and blocks %.3f)\n", result.seconds_tessellation,
                result.seconds_fields, result.seconds_quads, result.seconds_pattern);
    std::cout << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
