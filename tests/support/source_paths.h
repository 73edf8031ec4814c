#pragma once
// Paths to files of the source tree the tests read. VOUSSOIR_SOURCE_DIR is defined (tests/CMakeLists.txt)
// for the test files that name it or include this header.

#include <string>

namespace voussoir::test_support {

// tests/data/compas/NAME: the COMPAS files of scripts/make-compas-test-data.py.
inline std::string compas_data_path(const std::string& name) {
  return std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/compas/" + name;
}

}  // namespace voussoir::test_support
