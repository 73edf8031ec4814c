#pragma once
// What the viewer draws, picks and exports of a block assembly (Panozzo
// Sec. 6; the scene's `blocks`, core/scene_fields.h), GL-free: each block's
// fan triangles and polygon edges, its neighbours across the interfaces,
// its volume and centroid measured on its closed surface, a categorical
// colour that differs from every neighbour's, and the per-block scalar
// quantities the blocks view can be coloured by.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/scene_fields.h"

namespace voussoir::viewer {

// A per-block scalar the blocks view can colour by ("mass", "volume"; a
// `stand` result adds "interface force" and "cannot stand", add_stand_quantities).
struct BlockQuantity {
  std::string name;
  Eigen::VectorXd values;  // #B
};

struct BlockGeometry {
  Eigen::MatrixX3d points;  // #P by 3, shared by every block
  struct Block {
    std::vector<std::vector<int>> faces;  // outward polygons (rows of points)
    Eigen::MatrixX3i triangles;           // #T by 3 fan triangulation of faces, outward
    std::vector<int> triangle_face;       // #T face of each triangle
    Eigen::MatrixX2i edges;               // #E by 2 distinct polygon edges (a < b)
    std::vector<int> corners;             // distinct points of the block, ascending
    std::vector<int> neighbours;          // blocks sharing an interface, ascending
    bool support = false;
    double volume = 0, mass = 0;          // as stored in the scene
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();       // as stored in the scene
    double mesh_volume = 0;                                   // of the closed surface (divergence theorem)
    Eigen::Vector3d mesh_centroid = Eigen::Vector3d::Zero();  // of the solid
  };
  std::vector<Block> blocks;
  std::vector<int> palette_index;          // #B categorical colour (block_palette), neighbours differ
  std::vector<BlockQuantity> quantities;   // colouring choices
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // of the assembly (volume-weighted)
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();  // bounding box of the points

  int num_blocks() const { return static_cast<int>(blocks.size()); }
  bool empty() const { return blocks.empty(); }
};

// Builds the geometry of `assembly`. Block faces that name no point are
// skipped by the scene reader already; nothing here throws.
BlockGeometry build_block_geometry(const BlockAssembly& assembly);

// Exploded view: #B by 3 displacements, factor * (block centroid - assembly
// centroid). factor 0 gives the assembly as built.
Eigen::MatrixX3d exploded_offsets(const BlockGeometry& geometry, double factor);

// A block's pose in a simulation frame (RigidBodySimulationResult): rotated
// about its rest centroid (Block::centroid), then that centroid displaced.
struct BlockPose {
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

// Where each block is drawn and picked: its pose (poses: empty, or #B), then
// the exploded view's offset. Returns #B transforms of the scene's points.
std::vector<Eigen::Affine3d> block_placements(const BlockGeometry& geometry, double explode,
                                              const std::vector<BlockPose>& poses = {});

// Adds the stability result's per-block quantities: "interface force" (the
// largest resultant through any of the block's interfaces) when the assembly
// stands, "cannot stand" (1 for the blocks the relaxed LP names) when it
// does not. Interfaces naming no block of `geometry` are skipped.
void add_stand_quantities(const StandAnalysis& stand, BlockGeometry& geometry);

// The categorical palette (RGB in [0, 1]) of the blocks view and the export.
const std::vector<Eigen::Vector3f>& block_palette();

// Colours a graph so that adjacent nodes differ whenever the palette is
// larger than the node's degree (greedy, largest degree first, each node
// taking the least used free colour so the palette spreads evenly).
// Inputs:  neighbours  #N lists of adjacent nodes; colors  palette size
// Output:  #N colour indices in [0, colors)
std::vector<int> color_graph(const std::vector<std::vector<int>>& neighbours, int colors);

// Volume and centroid of the solid bounded by outward triangles (divergence
// theorem; exact for a closed, consistently oriented surface).
// Inputs:  points #P by 3; triangles #T by 3 rows of points
void solid_volume_centroid(const Eigen::MatrixX3d& points, const Eigen::MatrixX3i& triangles, double& volume,
                           Eigen::Vector3d& centroid);

// Empty when every polygon edge of `faces` is used exactly twice, once in
// each direction (closed, consistently oriented); otherwise what is wrong,
// naming the first bad edge by its points.
std::string closed_surface_problem(const std::vector<std::vector<int>>& faces);

// "block_0001" for block 0 (1-based, 4 digits or more).
std::string block_name(int block);

}  // namespace voussoir::viewer
