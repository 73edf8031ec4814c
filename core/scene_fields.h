#pragma once
// Typed module fields of a scene (docs/scene-format.md, "Fields added by
// modules"). Modules fill and use these structs; only core/scene_io.* reads
// and writes them, so each field is parsed and validated in one place.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace voussoir {

// `field`: an N-RoSy direction field sampled in plan, e.g. the cross field
// that shaped a generated form diagram (Panozzo et al. 2013 Sec. 4.2,
// Panozzo Eq. 8-10).
struct DirectionFieldSamples {
  // 4: cross field (directions up to quarter turns); 2: line field.
  int symmetry = 4;
  // #S by 2 plan positions of the samples.
  Eigen::MatrixX2d points;
  // #S, one representative direction per sample, radians from +x.
  Eigen::VectorXd angles;
  // A singular point of index index_numerator / symmetry (+-1 for a cross
  // field's +-1/4 singularities).
  struct Singularity {
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    int index_numerator = 0;
  };
  std::vector<Singularity> singularities;
};

// `quad_mesh`: a quad(-dominant) mesh Q in plan for `voussoir blocks` to
// cut blocks from instead of the form diagram (Panozzo et al. 2013 Sec. 6,
// "Initial quad mesh"); lifted onto the scene's surface.
struct PlanQuadMesh {
  // #Q by 2 plan positions, inside the form diagram.
  Eigen::MatrixX2d points;
  // Polygons (mostly quads), counter-clockwise in plan.
  std::vector<std::vector<int>> faces;
  // Supported vertices of Q.
  std::vector<int> supports;
};

// `blocks`: the stone blocks cut from a self-supporting surface
// (Panozzo et al. 2013 Sec. 6). Points are shared by all blocks, so two
// neighbours meet on exactly the same interface points.
struct BlockAssembly {
  // #P by 3 points of every block.
  Eigen::MatrixX3d points;
  struct Block {
    // Outward-oriented polygons (rows of `points`) bounding a closed
    // 2-manifold; non-planar faces are stored as triangles.
    std::vector<std::vector<int>> faces;
    // Faces of the quad mesh Q that the block's cell was made of.
    std::vector<int> cells;
    // True when the block rests on a support (held fixed in equilibrium checks).
    bool support = false;
    double volume = 0, mass = 0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  };
  std::vector<Block> blocks;
  // The contact between two neighbouring blocks (a < b): a polygon of shared
  // points, ordered counter-clockwise seen from block b, i.e. its normal
  // points from a into b.
  struct Interface {
    int a = -1, b = -1;
    std::vector<int> polygon;
  };
  std::vector<Interface> interfaces;
  // Shell thickness (extrusion +-thickness/2 along the surface normals) and
  // weight per unit volume, in scene units.
  double thickness = 0, density = 0;
  // "staggered" (Panozzo Sec. 6, Fig. 10 right) or "quads" (Fig. 10 left).
  std::string pattern;
};

// `force_diagram`: the reciprocal diagram Gamma* of the form diagram
// (Panozzo et al. 2013 Sec. 3, Fig. 2; for a power-diagram scene the power
// diagram rotated by +90 degrees, Liu et al. 2013 Sec. 3.1).
struct ForceDiagram {
  // #D by 2 positions: the duals of the faces in face order, then open-edge
  // chain or boundary-segment points.
  Eigen::MatrixX2d vertices;
  // #E by 2 dual edges aligned with the scene's edges (row e is the dual of
  // edge e), rows of `vertices`; [-1, -1] where an edge has no dual.
  Eigen::MatrixX2i edges;
};

// `boundary`: the plan domain of a power-diagram scene as loops of vertex
// indices (Liu et al. 2013 Sec. 3.4: the boundary polylines of the
// constrained Delaunay start).
struct DomainLoops {
  std::vector<int> outer;               // the outer loop; empty: the convex hull
  std::vector<std::vector<int>> holes;  // one loop per hole
};

// One entry of `segments`: a boundary segment S_k of a power-diagram thrust
// network and its tuple (a_k, b_k, h_k) (Liu et al. 2013 Sec. 3.4, Fig. 4):
// every lifted point (p, (|p|^2 - w) / 2) of its vertices lies on the plane
// z = a x + b y + h, and (a, b) is the power-diagram vertex where the duals
// of its boundary edges end. Given in an input, a tuple sets the weights of
// its vertices; written by a command (`fitted`), it is derived from them.
struct BoundarySegment {
  // Along the boundary loop; the supported ends first and last (when the
  // loop has two supports or more).
  std::vector<int> vertices;
  bool closed = false;         // the whole loop: the last vertex joins the first
  bool has_plane = true;       // a, b, h given (an input may list only the vertices)
  double a = 0, b = 0, h = 0;
  double plane_misfit = 0;     // fitted: max |lifted z - plane| over the vertices
  bool fitted = false;         // derived from the weights: not imposed on them again
};

// `stand`: the verdict of the rigid-block equilibrium LP on `blocks`
// (core/stability/rigid_block_equilibrium.h, `voussoir stand`).
struct StandAnalysis {
  bool stands = false;
  double friction = 0;
  // Per interface of `blocks.interfaces` (same order) when it stands: the
  // resultant force on b (from a) and its centre of pressure, and #corners by
  // 3 corner forces (normal, tangential t1, t2 in the interface frame).
  struct InterfaceForce {
    int a = -1, b = -1;
    Eigen::Vector3d resultant = Eigen::Vector3d::Zero(), point = Eigen::Vector3d::Zero();
    Eigen::MatrixX3d corner_forces;
  };
  std::vector<InterfaceForce> interfaces;
  // When it does not stand: the blocks whose equations the relaxed LP could
  // not satisfy.
  std::vector<int> failing_blocks;
  // The least friction coefficient with which it stands (< 0: none up to the
  // bisection's largest mu).
  double smallest_friction = -1;
  // The load factor of the point load, when one was given (load_block >= 0):
  // "bounded", "unbounded" (the load alone is carried; factor is then the
  // cap), "above cap" (finite, beyond the cap) or "does not stand".
  int load_block = -1;
  Eigen::Vector3d load = Eigen::Vector3d::Zero();
  double load_factor = 0;
  std::string load_status;
};

// `compas`: what a COMPAS 2 FormDiagram file holds beyond the scene's own
// fields (core/compas/compas_form_import.h), kept so `export-compas` writes
// the diagram back with its keys, its faces that carry no load and the
// attributes Voussoir does not use. Keys are COMPAS's integer identifiers.
struct CompasDiagramRecord {
  // The file's type ("compas_tna.diagrams/FormDiagram" or
  // "compas.datastructures/Mesh"), name and guid (may be empty).
  std::string dtype, name, guid;
  // #V ascending vertex keys: scene vertex i is COMPAS vertex vertex_keys[i].
  std::vector<long long> vertex_keys;
  // #F face keys of the scene's faces, in order.
  std::vector<long long> face_keys;
  // A face of the COMPAS mesh that is not a scene face: one with
  // `_is_loaded` false (a boundary or opening face), or one that walks a
  // vertex twice (the face COMPAS builds around a tree of lines, e.g. an arch).
  struct OtherFace {
    long long key = 0;
    std::vector<long long> vertices;  // vertex keys, in COMPAS's order
    bool loaded = false;              // its `_is_loaded`
  };
  std::vector<OtherFace> other_faces;
  // Kept verbatim (JSON objects): the mesh attributes, the default
  // attributes, and per vertex key, edge key "(u, v)" and face key the
  // attributes beyond those the scene holds (x, y, z, is_support, pz; q,
  // _is_edge; _is_loaded).
  nlohmann::json attributes = nlohmann::json::object();
  nlohmann::json default_vertex_attributes = nlohmann::json::object();
  nlohmann::json default_edge_attributes = nlohmann::json::object();
  nlohmann::json default_face_attributes = nlohmann::json::object();
  nlohmann::json vertex_attributes = nlohmann::json::object();
  nlohmann::json edge_attributes = nlohmann::json::object();
  nlohmann::json face_attributes = nlohmann::json::object();
  // COMPAS's key counters (the highest key given so far).
  long long max_vertex = -1, max_face = -1;
};

}  // namespace voussoir
