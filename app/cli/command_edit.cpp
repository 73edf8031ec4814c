// voussoir edit IN.json -o OUT.json: weight editing of a power-diagram scene
// (Liu et al. 2013 Sec. 5): falloff edit, topology-preserving Eq. 15, moved
// segment points (Fig. 10), sharp features (Fig. 11).

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "core/input_error.h"
#include "core/processing/scene_edit.h"
#include "core/scene_io.h"

namespace voussoir::cli {
namespace {

// A finite number filling the whole of `text`, or nullopt.
std::optional<double> finite_number(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// "x0,y0;x1,y1;..." -> rows, at least `min_points` of them; `given` is the
// option's whole value and `example` the option as it should be written, for messages.
Eigen::MatrixX2d parse_points(const std::string& text, const std::string& option, const std::string& example,
                              size_t min_points, const std::string& given) {
  std::vector<Eigen::Vector2d> points;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ';')) {
    const size_t comma = item.find(',');
    const std::optional<double> x = comma == std::string::npos ? std::nullopt : finite_number(item.substr(0, comma));
    const std::optional<double> y = comma == std::string::npos ? std::nullopt : finite_number(item.substr(comma + 1));
    if (!x || !y)
      throw InputError(option, given, "'" + item + "' is not a point 'x,y' of two finite numbers", "e.g. " + example);
    points.emplace_back(*x, *y);
  }
  if (points.size() < min_points)
    throw InputError(option, given, "needs at least " + std::to_string(min_points) + " point(s) 'x,y' separated by ';'",
                     "e.g. " + example);
  Eigen::MatrixX2d matrix(static_cast<Eigen::Index>(points.size()), 2);
  for (size_t k = 0; k < points.size(); ++k) matrix.row(static_cast<Eigen::Index>(k)) = points[k].transpose();
  return matrix;
}

// --segment-point K:A,B -> (K, [A, B]), K a segment of the scene's `count`.
std::pair<int, Eigen::Vector2d> parse_segment_point(const std::string& text, size_t count) {
  const std::string example = "--segment-point \"0:0.5,-1.3\"";
  const size_t colon = text.find(':');
  const std::string index = text.substr(0, colon);
  const bool digits = !index.empty() && index.size() <= 9 && index.find_first_not_of("0123456789") == std::string::npos;
  if (colon == std::string::npos || !digits)
    throw InputError("--segment-point", text, "is not K:A,B with K a segment index", "e.g. " + example);
  const int k = std::stoi(index);
  if (k >= static_cast<int>(count))
    throw InputError("--segment-point", text, "no segment " + index + " (the scene has " + std::to_string(count) + ")",
                     count == 0 ? "give a scene with \"segments\"" : "give K from 0 to " + std::to_string(count - 1));
  const Eigen::MatrixX2d point = parse_points(text.substr(colon + 1), "--segment-point", example, 1, text);
  if (point.rows() != 1) throw InputError("--segment-point", text, "gives more than one point", "e.g. " + example);
  return {k, point.row(0).transpose()};
}

}  // namespace

void add_edit_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, feature;
    std::vector<std::string> segment_points;
    std::optional<int> vertex;  // unset: not a single-vertex edit
    double change = 0, sigma = 0, width = 0, margin = 1e-3;
    bool keep_topology = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "edit",
      "Edit the power weights of a scene: --vertex I --change DW --sigma S (falloff exp(-|p-p_I|^2/S)), with "
      "--keep-topology for Liu Eq. 15 (Hodge star > 0 on every interior edge, Ceres); --feature \"x,y;x,y;...\" "
      "--change DW for a sharp feature (Fig. 11); --segment-point K:A,B to move segment K's point (Fig. 10). An "
      "edit that would hide vertices or cannot keep the topology is refused (exit 3) and nothing is written.");
  command->add_option("input", args->input, "Scene with weights, triangle faces, supports, loads")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--vertex", args->vertex, "Vertex whose weight changes (falloff edit)");
  command->add_option("--change", args->change, "Weight change at the vertex / along the feature")
      ->check(finite_number_check("WEIGHT CHANGE", [](double v) { return std::abs(v) <= 1e120; },
                                  "a finite number within +-1e120 (weights are squared lengths, as in scenes)"));
  command->add_option("--sigma", args->sigma, "Falloff sigma (squared plan distance); 0: only the vertex")->check(FiniteNonNegative);
  command->add_flag("--keep-topology", args->keep_topology, "Solve Liu Eq. 15 so that no edge flips");
  command->add_option("--feature", args->feature, "Sharp-feature polyline 'x,y;x,y;...' (plan)");
  command->add_option("--width", args->width, "Feature width; 0: half the mean edge length")->check(FiniteNonNegative)->capture_default_str();
  command->add_option("--segment-point", args->segment_points, "K:A,B moves segment K's point (a_k, b_k) (repeat)");
  command->add_option("--margin", args->margin, "Liu Eq. 15 margin: star >= margin x mean interior star")->check(FiniteNonNegative)->capture_default_str();
  command->callback([args] {
    Scene scene = read_scene(args->input);
    SceneEditSpec spec;
    spec.relative_star_margin = args->margin;
    spec.change = args->change;
    if (!args->segment_points.empty()) {
      spec.kind = SceneEditKind::SegmentPoints;
      const size_t count = scene.segments ? scene.segments->size() : 0;
      spec.segment_points = Eigen::MatrixX2d::Constant(static_cast<Eigen::Index>(count), 2,
                                                       std::numeric_limits<double>::quiet_NaN());
      for (const std::string& text : args->segment_points) {
        const auto [k, point] = parse_segment_point(text, count);
        spec.segment_points.row(k) = point.transpose();
      }
    } else if (!args->feature.empty()) {
      spec.kind = SceneEditKind::SharpFeature;
      spec.feature = parse_points(args->feature, "--feature", "--feature \"0.2,0.5;0.8,0.5\"", 2, args->feature);
      spec.width = args->width;
    } else {
      if (!args->vertex)
        throw InputError("command line", "voussoir edit", "say what to edit", "give --vertex, --feature or --segment-point");
      spec.kind = SceneEditKind::Vertex;
      spec.vertex = *args->vertex;
      spec.sigma = args->sigma;
      spec.keep_topology = args->keep_topology;
    }
    const SceneEditResult result = edit_scene(scene, spec, args->input);
    write_scene(scene, args->output);
    const WeightEditResult& edit = result.edit;
    std::cout << "edit " << result.kind << ": " << edit.edge_flips << " flips, topology "
              << (edit.topology_kept ? "kept" : "changed") << ", min interior star " << edit.min_interior_star
              << ", " << edit.seconds << " s\nwrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
