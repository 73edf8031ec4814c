#pragma once
// The `bestfit` block of a scene (docs/bestfit.md) read into typed parts
// before anything is built: the target H, the plan domain, the support
// selection and the fit options. The best-fit job and the form-diagram job
// (Panozzo et al. 2013 Sec. 4-5) both start from it; each part throws
// InputError naming `source` and the block's element (`bestfit.domain.spacing`).

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/bestfit/bestfit.h"
#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/height_target.h"
#include "core/bestfit/support_selection.h"
#include "core/progress.h"
#include "core/scene.h"

namespace voussoir {

// What the command line may set over the block.
struct SceneBestFitOverrides {
  std::optional<DescentMethod> method;
  std::optional<int> max_iterations;
  std::optional<double> spacing;      // form-diagram spacing for a domain
  std::optional<AreaMeasure> measure;  // load areas on the surface or in plan
  std::optional<double> max_hausdorff_normalized;  // fail when the fit is farther
  std::optional<int> hausdorff_divisions;  // d_H sample spacing: the bounding-box diagonal / this
  std::optional<bool> allow_approximate;  // accept a target that cannot stand (status "approximate: ...")
  ProgressCallback progress;  // between iterations; returning false cancels (core/progress.h)
  std::function<bool(int step)> last_pass_admits;  // test hook: BestFitOptions::last_pass_admits
};

// Largest generated form diagram (estimated from the domain's bounding box
// and the spacing); a smaller spacing is refused with an InputError naming
// bestfit.domain.spacing and the smallest spacing that would do. The
// triangulation takes about 20 s and 1 GB there (docs/bestfit.md); the fit
// itself has not been measured at that size.
inline constexpr double kMaxGeneratedVertices = 1000000;

// `bestfit.target`: H(x, y), and for a mesh target the mesh itself (the
// surface d_H is measured against).
struct TargetSpec {
  std::unique_ptr<HeightTarget> target;
  TriangleMesh surface;  // empty unless the target is a mesh
};

// `bestfit.domain`: either a structured grid (rectangle + cells) or a plan
// domain to be sampled at `spacing`.
struct DomainSpec {
  bool structured_grid = false;
  Eigen::Vector4d rectangle = Eigen::Vector4d::Zero();  // x0, y0, x1, y1 of the structured grid
  int cells_x = 0, cells_y = 0;
  PlanDomain plan;  // outer loop and holes (the grid's rectangle too)
  double spacing = 0;
  DomainRefinement refinement;  // pillars (from `bestfit.supports.points`) and smoothing
};

// `bestfit.supports`: the selection, and the pillars a generated form
// diagram puts a vertex at.
struct SupportsSpec {
  SupportSelection selection;
  std::vector<Eigen::Vector2d> points;               // `points`: pillars
  std::vector<std::vector<Eigen::Vector2d>> curves;  // `curves`: short supported curves inside
};

// The block itself (throws InputError when the scene has none).
const nlohmann::json& bestfit_block(const Scene& scene, const std::string& source);

// The `bestfit` block of `scene` with the height-field mesh at `mesh_path`
// (made absolute) as its target; for a scene without a block, a new one: the
// mesh's plan bounding box as a rectangle domain sampled at 1/15 of its longer
// side, every boundary vertex supported. Reads the mesh (InputError naming it
// when it cannot be read or is flat in plan).
nlohmann::json bestfit_block_with_mesh_target(const Scene& scene, const std::string& mesh_path);

// Relative mesh and image paths are resolved against `source`'s folder.
TargetSpec read_target_spec(const nlohmann::json& block, const std::string& source);
// `supports` gives the pillars that become vertices of a generated diagram.
DomainSpec read_domain_spec(const nlohmann::json& block, const std::string& source, const SupportsSpec& supports,
                            std::optional<double> spacing_override = {});
// The domain's shape alone (rectangle, disk or outer loop, and holes), for
// jobs that sample it their own way.
PlanDomain read_domain_shape(const nlohmann::json& block, const std::string& source);
SupportsSpec read_supports_spec(const nlohmann::json& block, const std::string& source);
// `bestfit.start`: "least_squares" (default: the least-squares reciprocal
// diagrams of Panozzo Sec. 5.1) or "force_densities" (the scene's own force
// densities, e.g. those a self-supporting target was made with; true is
// returned). Other values throw InputError.
bool read_start_from_force_densities(const nlohmann::json& block, const std::string& source);
// Fit options with the command line's overrides applied.
BestFitOptions read_fit_options(const nlohmann::json& block, const std::string& source,
                                const SceneBestFitOverrides& overrides);

// The lattice (or grid) form diagram of a domain (form_diagram_grid.h).
FormDiagram build_lattice_form_diagram(const DomainSpec& domain);

}  // namespace voussoir
