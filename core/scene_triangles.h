#pragma once
// A scene's faces as a triangle matrix and back, for the modules that work on
// triangle meshes only (power weights, editing; Liu et al. 2013 Sec. 3-5).

#include <Eigen/Core>
#include <string>

#include "core/scene.h"

namespace voussoir {

// Inputs:  scene        faces (polygons)
//          source       the file named in errors
//          requirement  why triangles are needed, e.g. "fit-weights needs triangles"
//          fix          what the user should do
// Output:  #F by 3 corner indices, in the faces' order
// Throws InputError(source, "faces[f]", "has N vertices; " + requirement, fix)
// at the first face that is not a triangle.
Eigen::MatrixX3i scene_triangles(const Scene& scene, const std::string& source, const std::string& requirement,
                                 const std::string& fix);

// Input:  triangles  #F by 3 corner indices
// Output: scene.faces, one triangle per face in the rows' order. Assigned in
//         place: a live edit stores every frame, and the face lists keep their
//         buffers (no allocation per face).
void set_scene_triangles(const Eigen::MatrixX3i& triangles, Scene& scene);

// True when the scene has faces and every face is a triangle.
bool scene_faces_are_triangles(const Scene& scene);

}  // namespace voussoir
