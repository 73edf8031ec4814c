#pragma once
// The intrados and extrados of a shell of known thickness around its middle
// surface S: p_v -+ t_v/2 s_v n_v, the offsets the blocks are extruded to
// (Panozzo et al. 2013 Sec. 6; core/blocks/extrude_blocks.h: n_v the
// area-weighted vertex normal, s_v the offset scale that keeps the thickness
// across creases, capped at 2), so the drawn shell is the blocks' envelope.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace voussoir {

struct ShellOffsets {
  Eigen::MatrixX3d intrados;  // #V by 3, below S (against the normals)
  Eigen::MatrixX3d extrados;  // #V by 3, above S
  std::string failure;        // why there are none (a vertex in no face); empty on success
  bool ok() const { return failure.empty() && intrados.rows() > 0; }
};

// Inputs:
//   points: #V by 3 positions of S
//   faces: polygons, counter-clockwise in plan (normals up)
//   thickness: #V shell thickness t_v (>= 0)
// Output: the offsets, or none with `failure` set when a vertex lies in no
// face or its normal vanishes (hidden vertices of a power-diagram scene).
ShellOffsets shell_offset_surfaces(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces,
                                   const Eigen::VectorXd& thickness);

}  // namespace voussoir
