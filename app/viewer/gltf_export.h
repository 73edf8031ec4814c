#pragma once
// glTF 2.0 export (.gltf with an embedded buffer, or .glb) of the viewer's
// structures, through tinygltf (GL-free). Every mesh keeps the scene's
// coordinates (scene units; scene z-up is glTF y-up: glTF (x, y, z) = scene
// (x, z, -y), which Blender's importer turns back into the scene's (x, y, z)):
//   node "3D surface" (no transform): the surface (TRIANGLES, NORMAL,
//        COLOR_0, _LOAD), the thrust network (LINES or tubes), the supports,
//        the target surface when present (an unsolved best-fit input: the
//        target alone);
//   node "Blocks" (no transform), when the scene has blocks (Panozzo Sec. 6):
//        one child node per block, block_0001, ... with its own mesh and
//        extras {block, centroid (scene coordinates, z up), volume, mass,
//        support, neighbours (names)};
//   node "Form diagram placement" -> "Form diagram": the plan network, power
//        diagram and circles, supports (or the domain of a best-fit input);
//   node "Force diagram placement" -> "Force diagram": the reciprocal diagram
//        in its own units (a dual edge is q x the plan length of its edge).
// The two placement nodes hold nothing but a translation that puts their
// diagram beside the surface (along +x); their children have no transform,
// so a diagram's vertices are its own coordinates. Node names are unique.
// Networks carry per-vertex attributes of their edge: _EDGE (the scene edge,
// as a float), _FORCE_DENSITY (q) and _HORIZONTAL_FORCE (q x plan length);
// the thrust network also _AXIAL_FORCE (q x length in space).

#include <string>

#include "app/viewer/color_map.h"
#include "app/viewer/scene_geometry.h"

namespace tinygltf {
class Model;
}

namespace voussoir::viewer {

struct GltfOptions {
  // Networks as tube meshes (TRIANGLES with normals; radius by force density
  // as the viewer's line width) and supports as small octahedra, instead of
  // LINES and POINTS, which Blender and three.js draw one pixel wide.
  bool tubes = false;
  // The surface coloured by the mean force density of its vertices' edges
  // (the viewer's Display option); otherwise stone, as the viewer's default.
  bool surface_colored_by_force_density = false;
  ColorOptions colors;  // the networks' colours, as the viewer's Display panel sets them
};

// The glTF model of a scene's views.
tinygltf::Model build_gltf_model(const SceneGeometry& geometry, const GltfOptions& options = {});

// Serialises a model: binary .glb bytes, or .gltf JSON with a data-URI buffer.
std::string gltf_bytes(tinygltf::Model& model, bool binary);

// Builds and writes `path` atomically; .glb is binary, anything else JSON.
void write_gltf(const SceneGeometry& geometry, const std::string& path, const GltfOptions& options = {});

}  // namespace voussoir::viewer
