#pragma once
// A mesh reader (read_off_mesh, read_ply_mesh) run on bytes written to a
// fresh file of the running test: what it read, or its InputError's message.

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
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

// Each case's bytes, as file "caseK" + extension, must read (an empty
// expected text) or be refused with a message holding the expected text and
// the file's name.
template <typename Reader>
void expect_reads_or_refusals(Reader reader, const std::string& extension,
                              const std::vector<std::pair<std::string, std::string>>& cases) {
  for (size_t k = 0; k < cases.size(); ++k) {
    const std::string name = "case" + std::to_string(k) + extension;
    const MeshRead read = read_mesh_bytes(reader, name, cases[k].first);
    if (cases[k].second.empty()) {
      EXPECT_EQ(read.error, "") << name;
      continue;
    }
    EXPECT_NE(read.error.find(cases[k].second), std::string::npos) << name << ": " << read.error;
    EXPECT_NE(read.error.find(name), std::string::npos) << read.error;
  }
}

}  // namespace voussoir::test_support
