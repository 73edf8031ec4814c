#pragma once
// ASCII OFF meshes, read with every count and index checked against the file
// (OpenMesh's reader takes the header's and each face's counts unchecked: a
// negative one became a 4-billion-corner face; docs/testing.md's fuzz runs).
//
// The format: a first line "OFF" (or COFF, NOFF, CNOFF, STOFF, ...: columns
// after x y z on a vertex line, and after a face's corners, are skipped), the
// counts "V F E" on that line or the next, V vertex lines "x y z ...", F face
// lines "n i_0 ... i_(n-1) ...". Lines starting with '#' and blank lines are
// skipped. Binary OFF and the 4OFF / nOFF dimensions are refused.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace voussoir {

// Inputs:
//   path  an .off file
// Outputs:
//   vertices  #V by 3 positions
//   polygons  #F lists of at least 3 distinct corner indices in [0, #V)
// Throws InputError naming the file and the line on anything else.
void read_off_mesh(const std::string& path, Eigen::MatrixX3d& vertices, std::vector<std::vector<int>>& polygons);

}  // namespace voussoir
