#pragma once
// PLY meshes (ASCII, binary little- and big-endian), read in double precision
// with every count and index checked against the file. OpenMesh's reader
// stores points in single precision and hung, crashed or allocated without
// bound on headers fuzz_target_readers made (docs/testing.md).
//
// The format (Turk 1994): a text header "ply", "format ascii|binary_little_endian|
// binary_big_endian 1.0", then "element NAME COUNT" each followed by its
// "property TYPE NAME" or "property list COUNT_TYPE TYPE NAME" lines, "comment"
// and "obj_info" lines anywhere, and "end_header"; then the elements' data in
// the header's order. Read here: the element "vertex" with scalar properties
// x, y and z, and the element "face" with a list "vertex_indices" (or
// "vertex_index"); every other element and property is read past.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace voussoir {

// Inputs:
//   path  a .ply file
// Outputs:
//   vertices  #V by 3 positions
//   polygons  #F lists of at least 3 distinct corner indices in [0, #V)
// Throws InputError naming the file and the header line, or the element and
// its index, on anything else.
void read_ply_mesh(const std::string& path, Eigen::MatrixX3d& vertices, std::vector<std::vector<int>>& polygons);

}  // namespace voussoir
