#pragma once
// Lines retracted from T-junctions, a clean-up of Gamma_+ (Panozzo et al.
// 2013 Sec. 4.2). An evenly spaced streamline (Jobard and Lefer 1997) ends
// where a parallel line comes within d_test of it, so its last edges lie in
// a strip that is already thin: the cross edges beside them are cut into
// two short pieces, and the face beyond its end (a T-junction) is a quad
// with a straight corner. Removing the line's last k edges joins each pair
// of pieces into one edge (the crossings on the line, straight once the
// line is gone, are dissolved) and moves the T-junction back by k
// crossings; removing the whole line, when its other end is a T-junction
// too or a boundary, removes the straight corners at both ends. Quads
// beside the line stay quads. For each T-junction the k (at most
// max_edges) is taken that most lowers the number of non-quad faces of
// Gamma (cells with no supported edge, quad_mesh_quality.h
// gamma_face_quads) over their count plus the number of edges out of
// [short_ratio h, long_ratio h] over theirs, when neither number rises.
// Each retraction is undone unless the new edges cross no
// edge, every new face is simple with positive area, and each new edge is
// within max_field_angle_degrees of the cross field (or no further off
// than the edges it replaces).

#include "core/remeshing/cross_field_sampler.h"
#include "core/remeshing/plan_graph.h"

#include <vector>

namespace voussoir {

struct TJunctionRetractionOptions {
  double edge_length = 0;         // h; edge lengths in [short_ratio h, long_ratio h] are in range
  double short_ratio = 0.6;
  double long_ratio = 1.5;
  double straight_degrees = 160;  // a vertex is dissolved only where its two remaining edges are this straight
  int max_edges = 8;              // a line is retracted by at most this many edges
  int rounds = 4;                 // passes over the T-junctions (faces traced again between them)
  const CrossFieldSampler* field = nullptr;  // if set, new edges keep to it
  double max_field_angle_degrees = 5;
};

struct TJunctionRetractions {
  int retractions = 0;    // T-junctions moved back or removed
  int lines_removed = 0;  // of which the whole line went (its other end a T-junction or a boundary)
  int edges_removed = 0;  // line edges removed
  int rounds = 0;         // rounds that retracted something
};

// Inputs:
//   graph      planar; its faces are traced here (trace_planar_faces)
//   supported  #chains: 1 for the chains of supported boundary edges
//   options    as above
// Output: graph with the retractions applied (unused vertices removed), and
// the counts. The caller checks the whole graph again.
TJunctionRetractions retract_t_junction_lines(PlanGraph& graph, const std::vector<char>& supported,
                                              const TJunctionRetractionOptions& options);

}  // namespace voussoir
