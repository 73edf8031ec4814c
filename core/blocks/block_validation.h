#pragma once
// Checks of a block assembly (Panozzo et al. 2013 Sec. 6): every block a
// closed, consistently oriented 2-manifold with positive volume and no
// self-intersection, neighbours sharing their interface polygons exactly,
// and the blocks' volumes adding up to the shell's.

#include <string>

#include "core/blocks/quad_surface_mesh.h"
#include "core/scene_fields.h"

namespace voussoir {

struct BlockValidation {
  bool valid = false;           // geometry_valid and volume_matches_shell
  // Every block closed, oriented, positive, free of self-intersection, and
  // every interface matched: what a thicker shell breaks.
  bool geometry_valid = false;
  // |volume_ratio - 1| <= volume_tolerance: what a quad mesh too coarse for
  // the surface's curvature breaks (faces turning so sharply around a vertex
  // that its offset scale is capped, extrude_blocks.h).
  bool volume_matches_shell = false;
  int num_blocks = 0;
  // Blocks with an edge not in exactly two faces walking it in opposite
  // directions (open, non-manifold or inconsistently oriented).
  int non_manifold_blocks = 0;
  int non_positive_volume_blocks = 0;
  // Blocks with two of their triangles intersecting: pairs sharing no corner
  // by an exact test, pairs sharing one corner by their opposite edges
  // against the other triangle (pairs sharing an edge are not tested).
  int self_intersecting_blocks = 0;
  // Interfaces whose two blocks do not bound them with the same faces,
  // reversed (or that are not on both blocks).
  int unmatched_interfaces = 0;
  // Largest distance of an interface's points from its best-fit plane.
  double max_interface_nonplanarity = 0;
  double min_volume = 0, max_volume = 0, total_volume = 0, total_mass = 0;
  double shell_volume = 0;       // thickness x area of S (as given)
  double volume_ratio = 0;       // total_volume / shell_volume
  std::string first_problem;     // the first failed check, for messages
};

// thickness x the area of Q (each face triangulated as the blocks' caps
// are, triangulated_area of core/blocks/polygon_triangulation.h).
double shell_volume(const QuadSurfaceMesh& mesh, double thickness);

//   shell_volume: the volume the blocks should add up to
//   volume_tolerance: relative, |total / shell - 1| <= tolerance
BlockValidation validate_blocks(const BlockAssembly& assembly, double shell_volume, double volume_tolerance = 0.01);

}  // namespace voussoir
