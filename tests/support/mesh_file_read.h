#pragma once
// A mesh reader (read_off_mesh, read_ply_mesh) run on bytes written to a
// fresh file of the running test: what it read, or its InputError's message.

#include <Eigen/Core>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "tests/support/temp_folder.h"

namespace voussoir::test_support {

struct MeshRead {
  Eigen::MatrixX3d vertices;
  std::vector<std::vector<int>> polygons;
  std::string error;  // the InputError's message, "" when read
};

template <typename Reader>
MeshRead read_mesh_bytes(Reader reader, const std::string& name, const std::string& bytes) {
  const std::string path = test_path(name);
  std::ofstream(path, std::ios::binary) << bytes;
  MeshRead read;
  try {
    reader(path, read.vertices, read.polygons);
  } catch (const InputError& error) {
    read.error = error.what();
  }
  std::remove(path.c_str());
  return read;
}

}  // namespace voussoir::test_support
