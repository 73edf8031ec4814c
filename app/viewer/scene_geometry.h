#pragma once
// Everything the viewer draws and picks, derived from a scene (GL-free):
// the 3D surface, the form diagram with its power diagram and power circles,
// and the reciprocal (force) diagram, with the correspondences used for
// linked hovering (edge e <-> dual edge e, face f <-> dual vertex f).
//
// The force diagram comes from the scene's "force_diagram" field
// (docs/scene-format.md) when present; otherwise, when the scene has weights
// and triangular faces, it is the power diagram of the weighted circumcentres
// (Liu et al. 2013 Sec. 3.1) rotated by +90 degrees.
//
// A best-fit input with no vertices yet (examples/bestfit/*.json) has its
// target instead: the target surface H over the form diagram best-fit would
// start from, the domain's boundary and the supports (core/bestfit/bestfit_start.h).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/block_geometry.h"
#include "core/bestfit/bestfit_start.h"
#include "core/scene.h"

namespace voussoir::viewer {

// Where the force diagram shown comes from.
enum class ForceDiagramSource {
  None,          // no force diagram
  Scene,         // the scene's "force_diagram"
  PowerDiagram,  // the power diagram rotated by 90 degrees (computed)
  Reciprocal,    // integrated from the force densities (computed)
};

// "scene", "power diagram (computed)", "reciprocal (computed)" or "" (none), for the panels.
std::string force_diagram_source_name(ForceDiagramSource source);

struct SceneGeometry {
  Eigen::MatrixX3d vertices;                  // #V by 3
  std::vector<std::vector<int>> faces;        // polygons
  Eigen::MatrixX3i triangles;                 // #T by 3 fan triangulation of faces
  std::vector<int> triangle_face;             // #T face index of each triangle
  Eigen::MatrixX2i edges;                     // #E by 2
  Eigen::MatrixX2i edge_faces;                // #E by 2 (left, right) faces, -1 none
  Eigen::VectorXd force_densities;            // #E (zeros when the scene has none)
  bool has_force_densities = false;
  std::vector<bool> supported;                // #V
  Eigen::VectorXd weights;                    // #V or empty
  Eigen::VectorXd target_heights;             // #V or empty ("target_heights")
  Eigen::VectorXd loads;                      // #V or empty
  Eigen::MatrixX2d power_vertices;            // #F weighted circumcentres (empty without a power diagram)
  Eigen::MatrixX2i power_edges;               // #E by 2 faces joined by a drawn power edge, -1 none
  // A best-fit scene without weights: the power diagram of the weights
  // integrated from its force diagram (core/power/weights_from_force_diagram.h),
  // with its largest vertex distance from the force diagram over the diagram's size.
  bool power_from_force_diagram = false;
  double power_disagreement = 0;
  // That integration with the inputs it came from: update_scene_geometry
  // reuses it while the plan, the faces and the force diagram are unchanged
  // (its L1 fit takes about 0.5 s on the Teaser; a height or display edit
  // changes none of them).
  struct PowerFromForceDiagram {
    long connectivity_id = 0;                 // 0: nothing integrated yet
    Eigen::MatrixX2d plan, force_vertices;
    Eigen::MatrixX2i force_edges;
    bool integrated = false;                  // false: the integration failed on these inputs
    Eigen::MatrixX2d power_vertices;
    double disagreement = 0;
  } power_from_force_cache;
  Eigen::MatrixX2d force_vertices;            // force diagram vertices
  Eigen::MatrixX2i force_edges;               // #E by 2 dual edges, [-1,-1] none
  ForceDiagramSource force_diagram_source = ForceDiagramSource::None;
  std::string force_diagram_absent;           // why a scene with force densities shows no force diagram
  // The scene's direction field (`field`, Panozzo Sec. 4.2), empty when absent.
  int field_symmetry = 4;
  Eigen::MatrixX2d field_points;              // #S plan positions
  Eigen::VectorXd field_angles;               // #S representative directions (radians)
  Eigen::MatrixX2d singular_points;           // plan positions of the field's singularities
  Eigen::VectorXi singular_indices;           // index numerators (index = numerator / symmetry)
  // Quality figures.
  double max_relative_residual = 0;           // of vertical equilibrium, when loads and q exist
  bool has_residual = false;
  int negative_hodge_stars = 0;               // edges where the triangulation is not regular (weights)
  // Weighted vertices in no face: hidden by the regular triangulation (empty
  // power cells, Liu et al. 2013 Sec. 3.2); they carry no force. Ascending.
  std::vector<int> hidden_vertices;
  // Support reactions R_i (core/support_reactions.h): #V by 3, zero rows away
  // from supports; empty without force densities. Their vertical sum and the
  // total load (equal when the network is in equilibrium).
  Eigen::MatrixX3d reactions;
  double total_vertical_reaction = 0, total_load = 0;
  // The shell's thickness (core/scene_thickness.h: blocks.thickness or
  // the per-vertex thickness), #V or empty, and its intrados and extrados (#V by 3 each,
  // core/blocks/shell_offsets.h; empty with the reason when they cannot be made).
  Eigen::VectorXd thickness;
  std::string thickness_source, thickness_failure;
  Eigen::MatrixX3d intrados, extrados;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Ones();  // bounding box of vertices
  // Identifies faces, edges, triangles and edge_faces: a new value whenever
  // they were rebuilt, the same while only positions and quantities change
  // (views and GPU buffers then keep their index data). 0: never built.
  long connectivity_id = 0;
  bool all_triangles = true;                  // every face is a triangle
  BlockGeometry blocks;                       // the scene's block assembly (empty without `blocks`)
  // An unsolved best-fit input: what it would be fitted to, or why its
  // "bestfit" block cannot be read (then bestfit_preview is empty).
  std::optional<BestFitPreview> bestfit_preview;
  std::string bestfit_preview_error;
  std::string source;                         // the scene's file (advice names it); empty: unknown
  std::optional<StandAnalysis> stand;         // the rigid-block verdict on it (`voussoir stand`)

  int num_vertices() const { return static_cast<int>(vertices.rows()); }
  int num_edges() const { return static_cast<int>(edges.rows()); }
  int num_faces() const { return static_cast<int>(faces.size()); }
  bool has_weights() const { return weights.size() == vertices.rows() && weights.size() > 0; }
  bool has_force_diagram() const { return force_diagram_source != ForceDiagramSource::None; }
  bool has_blocks() const { return !blocks.empty(); }
};

// `source` is the scene's file: relative target files of a best-fit input
// are read beside it, and the views' advice names it.
SceneGeometry build_scene_geometry(const Scene& scene, const std::string& source = "");

// The same in place: connectivity is rebuilt only when the scene's faces or
// edges differ from those of `geometry`; every other field is recomputed.
void update_scene_geometry(const Scene& scene, SceneGeometry& geometry, const std::string& source = "");

// The unsupported vertex nearest the centre of the plan's bounding box, -1
// when every vertex is supported (the benchmark's and the window test's circle).
int central_unsupported_vertex(const SceneGeometry& geometry);

// Histogram of the force densities: `bins` counts over [min, max].
struct Histogram {
  std::vector<float> counts;
  double min = 0, max = 1;
};
Histogram force_density_histogram(const SceneGeometry& geometry, int bins);

}  // namespace voussoir::viewer
