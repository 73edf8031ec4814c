#pragma once
// Lines continued across T-junctions, a clean-up of Gamma_+ (Panozzo et al.
// 2013 Sec. 4.2). An evenly spaced streamline (Jobard and Lefer 1997) ends
// where a parallel line comes within d_test of it, and starts where two lines
// have drifted 1.6 h apart; either end leaves a crossing with a straight
// corner (a T-junction), so the face beyond it is a quad with one corner too
// many. Continuing the line from that corner through the strip of quads ahead
// of it, each crossed edge split where the line crosses it (at the same
// fraction as the T-junction splits its side), turns the pentagon and every
// quad it crosses into two quads, provided the line ends well: on another
// T-junction facing it (the pentagon there becomes two quads too) or on a
// supported boundary edge. A line that would end anywhere else, cross more
// than max_faces faces, or make an edge shorter than min_length is not made.

#include "core/remeshing/plan_graph.h"

#include <vector>

namespace voussoir {

struct TJunctionOptions {
  double straight_degrees = 20;  // a corner within this of 180 degrees is straight (a T-junction)
  int max_faces = 6;             // a continued line crosses at most this many faces
  double min_length = 0;         // no edge made or split is shorter (about 0.6 h)
};

struct TJunctionLines {
  int lines = 0;         // continued lines
  int paired = 0;        // of which end on another T-junction (the rest on a supported boundary)
  int vertices_added = 0;
};

// Inputs:
//   graph      planar, faces CCW as trace_planar_faces finds them
//   supported  #chains: 1 for the chains of supported boundary edges
//   options    as above
// Output: graph with the lines added (each checked: no edge crosses, every
// face keeps a positive area), and the counts.
TJunctionLines continue_t_junction_lines(PlanGraph& graph, const std::vector<char>& supported,
                                         const TJunctionOptions& options);

}  // namespace voussoir
