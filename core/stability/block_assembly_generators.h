#pragma once
// Generated block assemblies with known answers, for the tests and the
// benchmark of the rigid-block LP and the simulation: boxes, stacks on a
// slope, overhanging stacks, semicircular voussoir arches with radial joints
// and staggered barrel vaults. All in metres, z up, weights from `density`
// (kg/m^3) times volume; support blocks are listed first.

#include "core/scene_fields.h"

namespace voussoir {

// One free box (size sx, sy, sz) resting centred on a larger support box.
BlockAssembly box_on_support(double sx = 1.0, double sy = 1.0, double sz = 0.5, double density = 2000);

// `count` boxes (size sx, sy, sz) stacked on a support whose top is tilted
// by `slope` radians about the y axis: the stack slides (rigid-block
// friction) exactly when tan(slope) > mu. Block 0 is the support.
BlockAssembly stack_on_slope(double slope, int count = 2, double sx = 1.0, double sy = 1.0, double sz = 0.25,
                             double density = 2000);

// `count` boxes of length `length` (x), each shifted by `shift` along +x over
// the one below, on a wide support. Tips iff shift > length / count (the
// sub-stack above the first block has its centroid past that block's edge).
BlockAssembly overhanging_stack(int count, double shift, double length = 1.0, double height = 0.2,
                                double depth = 0.5, double density = 2000);

// A flat lintel: `count` boxes in a row along x (together `span` long,
// `thickness` tall, `depth` deep) between two support boxes, every joint
// vertical. With count = 1, a block wedged between two supports. A straight
// horizontal strut fits through every joint, so between the fixed supports
// any compression, and with friction any point load, is carried.
BlockAssembly flat_lintel(int count, double span = 1.0, double thickness = 0.5, double depth = 0.5,
                          double density = 2000);

// A semicircular arch (centre line radius `radius`, thickness
// thickness_over_radius * radius, depth `depth` along y) of `voussoirs` blocks
// between radial joints, on two support blocks at its springings. Volumes,
// masses and centroids are the annular sectors' exact ones (the faces are
// chords). The classical minimum is t/R = 0.1075 (Milankovitch 1907).
BlockAssembly semicircular_arch(int voussoirs, double thickness_over_radius, double radius = 2.0,
                                double depth = 0.5, double density = 2000);

// A barrel vault: `rings` semicircular arches side by side along y, odd rings
// shifted by half a voussoir (staggered joints, half voussoirs at their
// springings), on two long support blocks. Ring r meets ring r + 1 on the
// overlaps of their faces.
BlockAssembly staggered_barrel_vault(int rings, int voussoirs, double thickness_over_radius = 0.15,
                                     double radius = 2.0, double ring_depth = 0.4, double density = 2000);

}  // namespace voussoir
