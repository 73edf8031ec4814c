#include "core/bestfit/bestfit_start.h"

#include <algorithm>

#include "core/bestfit/bestfit_spec.h"
#include "core/input_error.h"
#include "core/network.h"

namespace voussoir {

BestFitStart bestfit_start(const Scene& scene, const nlohmann::json& block, const std::string& source,
                           std::optional<double> spacing) {
  BestFitStart start;
  const SupportsSpec supports = read_supports_spec(block, source);
  if (scene.num_vertices() > 0) {
    if (scene.faces.empty())
      throw InputError(source, "faces", "are missing", "give the form diagram's faces (CCW in plan)");
    start.plan = scene.vertices.leftCols<2>();
    start.faces = scene.faces;
    start.edges = scene.edges;
    start.boundary_loops = boundary_loops(start.plan, start.faces);
  } else {
    FormDiagram diagram = build_lattice_form_diagram(read_domain_spec(block, source, supports, spacing));
    start.plan = std::move(diagram.vertices);
    start.faces = std::move(diagram.faces);
    start.edges = edges_from_faces(start.faces);
    start.boundary_loops = std::move(diagram.boundary_loops);
  }
  start.supports = scene.supports;
  if (block.contains("supports")) {
    const std::vector<int> selected = select_supports(start.plan, start.boundary_loops, supports.selection);
    start.supports.insert(start.supports.end(), selected.begin(), selected.end());
    std::sort(start.supports.begin(), start.supports.end());
    start.supports.erase(std::unique(start.supports.begin(), start.supports.end()), start.supports.end());
  }
  return start;
}

BestFitPreview preview_scene_bestfit(const Scene& scene, const std::string& source) {
  const nlohmann::json& block = bestfit_block(scene, source);
  const TargetSpec target = read_target_spec(block, source);
  BestFitPreview preview;
  preview.start = bestfit_start(scene, block, source);
  preview.target_heights = target.target->heights(preview.start.plan);
  preview.target = target.target->description();
  return preview;
}

}  // namespace voussoir
