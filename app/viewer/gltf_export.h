#pragma once
// glTF 2.0 export (.gltf with an embedded buffer, or .glb) of the viewer's
// structures, through tinygltf (GL-free):
//   node "3D surface":   the surface (TRIANGLES, NORMAL, COLOR_0 = force-
//                        density colours), the thrust network (LINES), the
//                        supports (POINTS), the target ghost when present;
//   node "Form diagram": the plan network, power diagram and power circles
//                        (LINES), placed beside the surface;
//   node "Force diagram": the reciprocal diagram (LINES), scaled to the
//                        surface's plan size and placed beside the form.
//   node "Blocks":       when the scene has blocks (Panozzo Sec. 6), one child
//                        node per block, block_0001, block_0002, ... with its
//                        own mesh (its distinct corners, outward TRIANGLES,
//                        the block's palette colour) and extras {block,
//                        centroid (scene coordinates, z up), volume, mass,
//                        support, neighbours (names)}, beside the force diagram.
// Every view becomes one node with one child node per structure. Scene z-up
// is mapped to glTF y-up.

#include <string>

#include "app/viewer/scene_geometry.h"

namespace tinygltf {
class Model;
}

namespace voussoir::viewer {

// The glTF model of a scene's views.
tinygltf::Model build_gltf_model(const SceneGeometry& geometry);

// Serialises a model: binary .glb bytes, or .gltf JSON with a data-URI buffer.
std::string gltf_bytes(tinygltf::Model& model, bool binary);

// Builds and writes `path` atomically; .glb is binary, anything else JSON.
void write_gltf(const SceneGeometry& geometry, const std::string& path);

}  // namespace voussoir::viewer
