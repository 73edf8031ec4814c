#pragma once
// Collapse of short edges, the last clean-up of Gamma_+ (Panozzo et al. 2013
// Sec. 4.2; Alliez et al. 2003 clean-up). Evenly spaced streamlines leave
// edges shorter than the spacing where a line ends beside a crossing (the
// T-junction's pentagon), where two lines cross a boundary close together
// (a clipped triangle) and beside singularities. An edge shorter than
// min_length is collapsed when every face beside it has five or more
// corners (it keeps at least four) or is a triangle (which goes): such a
// collapse never makes a non-quad and turns a pentagon into a quad.
// Collapses that do so, then the shortest, go first. Ends as in
// vertex_merging.h: a free vertex moves onto a chain vertex, two free ones
// meet halfway, two chain vertices only when one lies on every chain of
// the other, corners never move or go; so open-edge chains stay exactly on
// their boundary. A collapse that would make edges cross, touch or overlap,
// a face of area <= 0 or a face visiting a vertex twice is undone, and so
// is one that turns an edge at the kept vertex further off the cross field
// than max_field_angle_degrees (and further than it was): the moved end
// drags its edges, and Gamma_+'s edges must follow the field. Optionally
// (relax_onto_field) such a collapse is tried again with the free vertices
// at and beside the kept one placed on the field lines through their
// neighbours (a 2 by 2 least-squares solve each, a few Gauss-Seidel sweeps).

#include "core/remeshing/cross_field_sampler.h"
#include "core/remeshing/plan_graph.h"

#include <vector>

namespace voussoir {

struct ShortEdgeCollapseOptions {
  double min_length = 0;  // edges shorter than this are candidates (about 0.6 h)
  const CrossFieldSampler* field = nullptr;  // if set, collapses keep edges along it
  double max_field_angle_degrees = 5;        // the goal for the mean edge-to-field angle
  // A collapse refused off the field is tried again with the free vertices
  // at and beside the kept one moved onto their field lines (at most
  // min_length each). Off: on the nine examples it adds 0-5 collapses and
  // moves item 7's figures by less than the spacing search's own scatter
  // (docs/form-diagrams.md, Short edges: census and field-aligned placement).
  bool relax_onto_field = false;
};

struct ShortEdgeCollapses {
  int collapses = 0;
  int pentagons_made_quads = 0;  // faces beside a collapsed edge that went from 5 corners to 4
  int triangles_removed = 0;
  int refused_off_field = 0;  // collapses undone because an edge turned off the field
  int relaxed = 0;            // collapses made with vertices moved onto the field (relax_onto_field)
};

// Inputs:
//   graph    planar, with its faces
//   faces    #F interior faces, CCW vertex lists (trace_planar_faces)
//   options  as above
// Output: graph with the collapses applied (unused vertices removed; its
// faces are to be traced again), and the counts.
ShortEdgeCollapses collapse_short_edges(PlanGraph& graph, const std::vector<std::vector<int>>& faces,
                                        const ShortEdgeCollapseOptions& options);

}  // namespace voussoir
