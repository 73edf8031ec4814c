#pragma once
// Field-aligned quad-dominant remeshing of a plan domain: the initial form
// diagram Gamma_+ of Panozzo et al. 2013 Sec. 4.2 (last part), made from a
// cross field on the dense plan mesh M.
//
// Method (docs/form-diagrams.md): evenly spaced streamlines of both
// families of the cross field (Jobard and Lefer 1997), the open edges,
// supported edges and features as lines from the start, the exact planar
// arrangement of all of them (CGAL Arrangement_2), then the clean-up of
// Alliez et al. 2003: pieces outside the domain and dangling pieces go,
// paths become straight edges, crossings closer than merge_ratio * h merge
// (and, as an option, crossings that clip triangles off straight supported
// boundaries move onto them, core/remeshing/boundary_snapping.h); lines that
// end at T-junctions are continued where they can end well
// (core/remeshing/t_junction_lines.h); edges shorter than 0.6 h are
// collapsed where that makes no non-quad (core/remeshing/short_edge_collapse.h);
// lines are retracted from T-junctions in thin strips
// (core/remeshing/t_junction_retraction.h).
// Edge chains lie on open edges and features because the chains are lines
// of the arrangement (Panozzo: "we force edge chains to snap to open edges
// and sharp features"); supported edges are kept as boundary, to be removed
// combinatorially later (Panozzo Sec. 3).

#include "core/fields/plan_mesh.h"
#include "core/remeshing/chain_polylines.h"
#include "core/remeshing/cross_field_sampler.h"
#include "core/remeshing/separatrix_directions.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace voussoir {

struct FieldAlignedQuadsOptions {
  double edge_length = 0;      // h; when 0, chosen for about target_vertices vertices
  int target_vertices = 500;   // the paper's resolution (Panozzo Sec. 4.2)
  // The streamline spacing that gives h: lines stop short of converging
  // neighbours and boundaries clip cells, so spacing h alone makes edges
  // shorter than h. With match_face_count the spacing is corrected by
  // sqrt(F / F*) until the face count F is within face_count_tolerance of
  // F* = A / h^2 (A the area of the faces), at most max_passes remeshings,
  // the closest kept. Without it, spacing h (and, when edge_length is 0, a
  // second pass at h sqrt(V / N) when V misses N by more than 15 %).
  bool match_face_count = true;
  double face_count_tolerance = 0.05;
  int max_passes = 4;
  double merge_ratio = 0.3;    // crossings closer than this * h merge
  // A streamline stops test_ratio * spacing from a parallel one, and a new one
  // starts where seed_ratio * spacing is free of parallel ones: so parallel
  // lines lie 0.6-1.5 spacings apart, the range of lengths asked of Gamma_+
  // (issue 12 item 7; Jobard and Lefer 1997 use 0.5 and 0.8).
  double test_ratio = 0.6;
  double seed_ratio = 0.75;
  double step_ratio = 0.2;     // integration step / h
  // A line near a parallel one runs on only where it meets it; elsewhere
  // it stops, so no T-junction is left inside a strip thinner than
  // test_ratio spacings (StreamlineOptions::run_on_only_to_meet). Off:
  // on the examples it trades quads for lengths (docs/form-diagrams.md).
  bool run_on_only_to_meet = false;
  // Crossings that clip triangles off straight supported boundaries moved
  // onto them (boundary_snapping.h). Off: measured on the examples it gains
  // 0.5-1.5 points of quad share and turns the moved edges off the field
  // (docs/form-diagrams.md, Limits).
  bool snap_boundary_crossings = false;
  double snap_ratio = 0.3;     // a crossing moves at most this * h onto the boundary
  // Lines continued from T-junctions to a T-junction facing them or to a
  // supported boundary (t_junction_lines.h), no edge made shorter than
  // t_junction_length_ratio * h.
  bool continue_t_junctions = true;
  double t_junction_length_ratio = 0.4;
  // Edges shorter than short_edge_ratio * h collapsed where no face beside
  // them becomes a non-quad (short_edge_collapse.h).
  bool collapse_short_edges = true;
  double short_edge_ratio = 0.6;
  // Collapses refused off the field tried again with the free vertices
  // around them placed on the field (short_edge_collapse.h; off, measured
  // in docs/form-diagrams.md).
  bool relax_collapses_onto_field = false;
  // Lines retracted from their T-junctions where that removes non-quad
  // faces of Gamma or edges out of [0.6 h, 1.5 h] and adds neither
  // (t_junction_retraction.h), on the pass the face-count search keeps.
  bool retract_t_junction_lines = true;
  // Each singular point given gets a vertex of valence 4 - k (index k/4):
  // its separatrices are traced before any other line
  // (separatrix_directions.h). Off: on the examples it lowers the quad
  // share (docs/form-diagrams.md).
  bool separatrices = false;
};

enum class EdgeKind { Interior, OpenEdge, SupportedEdge, Feature };

struct VertexFlags {
  bool open_edge = false;       // on an open-edge chain
  bool supported_edge = false;  // on a supported-edge chain
  bool feature = false;         // on a feature chain
  bool corner = false;          // a chain end or a sharp turn of a chain
};

// A returned Gamma_+ always passed the final check: planar (exact), every
// face simple, counter-clockwise, of positive area, one component, and
// V - E + F = 1 - holes. When the check fails even without merging,
// field_aligned_quads throws NumericalFailure saying what failed.
enum class QuadMeshStatus {
  Valid,         // checked, with the close crossings merged
  MergesUndone,  // checked; merging had broken the check, so the graph before merging is returned
};

struct FieldAlignedQuads {
  Eigen::MatrixX2d vertices;               // #V by 2 plan positions
  std::vector<std::vector<int>> faces;     // #F faces, vertex indices counter-clockwise
  Eigen::MatrixX2i edges;                  // #E by 2 vertex pairs
  std::vector<EdgeKind> edge_kinds;        // #E
  std::vector<int> edge_chains;            // #E input chain an edge lies on, -1 for interior edges
  std::vector<VertexFlags> vertex_flags;   // #V
  double edge_length = 0;                  // h: the target (match_face_count), else the spacing used
  double spacing = 0;                      // streamline spacing of the pass returned
  int holes = 0;                           // boundary loops of the domain minus one
  int passes = 1;                          // remeshings made
  // Counters of the stages.
  int streamlines = 0;
  int seeds_tried = 0;
  int arrangement_vertices = 0;
  int outside_edges_removed = 0;
  int dangling_edges_removed = 0;
  int path_vertices_kept = 0;   // intermediate vertices kept so that straight edges do not cross
  int merges = 0;
  int boundary_snaps = 0;       // crossings moved onto supported boundaries (snap_boundary_crossings)
  int t_junction_lines = 0;     // lines continued from T-junctions (continue_t_junctions)
  int t_junction_pairs = 0;     // of which end on another T-junction
  int short_edge_collapses = 0; // short edges collapsed (collapse_short_edges)
  int t_junction_retractions = 0;  // T-junctions moved back or removed (retract_t_junction_lines)
  int t_junction_lines_removed = 0;  // of which the whole line went
  int separatrix_points = 0;    // singular points given separatrices (separatrices)
  int separatrix_lines = 0;     // separatrices traced from them
  QuadMeshStatus status = QuadMeshStatus::Valid;
  std::string message;
  double seconds = 0;              // whole call
  double streamline_seconds = 0;   // of which tracing (of the pass returned)
  double arrangement_seconds = 0;  // of which the exact arrangement (of the pass returned)
  double setup_seconds = 0;        // of which the sampler and the chains' polylines
  std::vector<double> pass_seconds;  // of which each remeshing pass, in order
  int pass_kept = 1;                 // the pass returned (1-based)
  double retraction_seconds = 0;   // of which the T-junction retraction on the pass kept
};

// What the remesher reads of M and its chains before the field: the chains'
// polylines and the sampler's point location and corner angles. Nothing when
// the chains or M are not valid (field_aligned_quads then makes them and
// throws what that throws).
struct FieldAlignedQuadsMeshData {
  ChainPolylines lines;
  CrossFieldSamplerMesh sampler;
};
std::optional<FieldAlignedQuadsMeshData> field_aligned_quads_mesh_data(const PlanTriangleMesh& mesh,
                                                                       const std::vector<ConstraintChain>& chains);

// Inputs:
//   mesh     M: #V by 2 positions, #T by 3 CCW triangles
//   chains   constraint chains covering every boundary edge of M (open or
//            supported), plus feature chains inside
//   angles   #T representative cross-field angles (radians from +x)
//   options  resolution and tolerances
//   singular_points  the field's singularities (used with options.separatrices)
// Output: Gamma_+ with flags, counters and status.
// Throws InputError for inconsistent input (naming the triangle, chain or
// edge), NumericalFailure if no valid graph was reached; never returns NaN.
//   made     field_aligned_quads_mesh_data(mesh, chains) if already made
//            (e.g. on a spare core while the field was solved), else made here
FieldAlignedQuads field_aligned_quads(const PlanTriangleMesh& mesh, const std::vector<ConstraintChain>& chains,
                                      const Eigen::VectorXd& angles, const FieldAlignedQuadsOptions& options = {},
                                      const std::vector<SingularPoint>& singular_points = {},
                                      std::optional<FieldAlignedQuadsMeshData> made = std::nullopt);

}  // namespace voussoir
