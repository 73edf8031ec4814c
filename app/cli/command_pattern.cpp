// voussoir pattern KIND -o OUT.json: a form-diagram pattern as compas_tna makes it.

#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "core/compas/form_pattern.h"
#include "core/scene_io.h"

namespace voussoir::cli {

namespace {

struct PatternArguments {
  std::string kind, output, supports = "corners", spacing;
  std::vector<double> x_span, y_span, center;
  double size = 10, radius = 5, oculus = 0, rise = 1, span = 2, x0 = 0;
  int n = 0, nx = 10, ny = 10, fans = 10, hoops = 0, parallels = 20;
};

// The core's options of the pattern the command line asks for.
FormPatternOptions pattern_options(const PatternArguments& args, const CLI::App& command) {
  PlanRectangle rectangle;
  if (command.get_option("--size")->count()) rectangle = {0, args.size, 0, args.size};
  if (args.x_span.size() == 2) rectangle.x0 = args.x_span[0], rectangle.x1 = args.x_span[1];
  if (args.y_span.size() == 2) rectangle.y0 = args.y_span[0], rectangle.y1 = args.y_span[1];
  const PatternSupports supports = args.supports == "all" ? PatternSupports::All : PatternSupports::Corners;
  const bool n_given = command.get_option("--n")->count() > 0;
  FormPatternOptions options;
  if (args.kind == "ortho") {
    options.kind = PatternKind::Ortho;
    options.ortho = {rectangle, n_given ? args.n : args.nx, n_given ? args.n : args.ny, supports};
  } else if (args.kind == "cross") {
    options.kind = PatternKind::Cross;
    options.cross = {rectangle, n_given ? args.n : 10, supports};
  } else if (args.kind == "fan") {
    options.kind = PatternKind::Fan;
    options.fan = {rectangle, args.fans, args.hoops > 0 ? args.hoops : 10, supports};
  } else if (args.kind == "circular") {
    options.kind = PatternKind::Circular;
    CircularPatternOptions& circular = options.circular;
    if (args.center.size() == 2) circular.center = {args.center[0], args.center[1]};
    circular.radius = args.radius;
    circular.n_hoops = args.hoops > 0 ? args.hoops : 8;
    circular.n_parallels = args.parallels;
    circular.oculus_radius = args.oculus;
    if (args.spacing == "sphere") circular.spacing = CircularPatternOptions::Spacing::Sphere;
  } else {
    options.kind = PatternKind::Arch;
    options.arch = {args.rise, args.span, args.x0, n_given ? args.n : 100,
                    args.spacing == "equal" ? ArchPatternOptions::Spacing::Equal : ArchPatternOptions::Spacing::Circle};
  }
  return options;
}

}  // namespace

void add_pattern_command(CLI::App& app) {
  auto args = std::make_shared<PatternArguments>();
  CLI::App* command = app.add_subcommand("pattern", "Make a form-diagram pattern as compas_tna makes it");
  command->footer(
      "KIND: ortho (create_ortho), cross (create_cross), fan (create_fan), circular (create_circular_radial, "
      "--spacing sphere: create_circular_radial_spaced), arch (create_arch, --spacing equal: "
      "create_arch_equally_spaced). Defaults are compas_tna 0.9's. Writes vertices, faces (or the arch's edges), "
      "the supports compas_tna assigns and force density 1 on every edge; no loads. See docs/compas.md.");
  command->add_option("kind", args->kind, "ortho, cross, fan, circular or arch")
      ->required()
      ->check(CLI::IsMember({"ortho", "cross", "fan", "circular", "arch"}));
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  std::map<std::string, std::set<std::string>> applies;
  auto option = [&](CLI::Option* added, std::set<std::string> kinds) {
    applies[added->get_name()] = std::move(kinds);
    return added;
  };
  const std::set<std::string> rectangular = {"ortho", "cross", "fan"};
  option(command->add_option("--size", args->size, "Square plan [0, L] x [0, L] (default 10)")->check(FinitePositive),
         rectangular);
  option(command->add_option("--x-span", args->x_span, "X0,X1 of the plan rectangle (default 0,10)")
             ->delimiter(',')
             ->expected(2)
             ->check(FiniteNumber),
         rectangular);
  option(command->add_option("--y-span", args->y_span, "Y0,Y1 of the plan rectangle (default 0,10)")
             ->delimiter(',')
             ->expected(2)
             ->check(FiniteNumber),
         rectangular);
  option(command->add_option("--supports", args->supports, "corners (default) or all boundary vertices")
             ->check(CLI::IsMember({"corners", "all"})),
         rectangular);
  option(command->add_option("--n", args->n, "ortho: nx = ny = N; cross: N (even, default 10); arch: vertices (default 100)")
             ->check(WholePositive),
         {"ortho", "cross", "arch"});
  option(command->add_option("--nx", args->nx, "ortho: quads along x (default 10)")->check(WholePositive), {"ortho"});
  option(command->add_option("--ny", args->ny, "ortho: quads along y (default 10)")->check(WholePositive), {"ortho"});
  option(command->add_option("--fans", args->fans, "fan: n_fans, even (default 10)")->check(WholePositive), {"fan"});
  option(command->add_option("--hoops", args->hoops, "fan: n_hoops, even (default 10); circular: hoops (default 8)")
             ->check(WholePositive),
         {"fan", "circular"});
  option(command->add_option("--parallels", args->parallels, "circular: meridians (default 20)")->check(WholePositive),
         {"circular"});
  option(command->add_option("--radius", args->radius, "circular: radius (default 5)")->check(FinitePositive), {"circular"});
  option(command->add_option("--center", args->center, "circular: X,Y of the centre (default 5,5)")
             ->delimiter(',')
             ->expected(2)
             ->check(FiniteNumber),
         {"circular"});
  option(command->add_option("--oculus", args->oculus, "circular: oculus radius, 0 for none (default 0)")
             ->check(FiniteNonNegative),
         {"circular"});
  option(command->add_option("--spacing", args->spacing,
                             "circular: plan (default) or sphere; arch: circle (default) or equal")
             ->check(CLI::IsMember({"plan", "sphere", "circle", "equal"})),
         {"circular", "arch"});
  option(command->add_option("--rise", args->rise, "arch: rise H (default 1)")->check(FinitePositive), {"arch"});
  option(command->add_option("--span", args->span, "arch: span L (default 2)")->check(FinitePositive), {"arch"});
  option(command->add_option("--x0", args->x0, "arch: x of the first springing (default 0)")->check(FiniteNumber), {"arch"});

  command->callback([args, command, applies] {
    for (const auto& [name, kinds] : applies)
      if (command->get_option(name)->count() && !kinds.count(args->kind))
        throw CLI::ValidationError(name, "does not apply to the " + args->kind + " pattern");
    const std::map<std::string, std::set<std::string>> spacing_of = {{"circular", {"plan", "sphere"}},
                                                                     {"arch", {"circle", "equal"}}};
    if (!args->spacing.empty() && !spacing_of.at(args->kind).count(args->spacing))
      throw CLI::ValidationError("--spacing", args->spacing + " is not a spacing of the " + args->kind + " pattern");
    const FormPatternOptions options = pattern_options(*args, *command);
    const Scene scene = form_pattern_scene(options);
    write_scene(scene, args->output);
    std::cout << "pattern " << args->kind << ": " << scene.num_vertices() << " vertices, " << scene.num_edges()
              << " edges, " << scene.faces.size() << " faces, " << scene.supports.size() << " supports\n"
              << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
