// libFuzzer harness: the best-fit target readers (core/bestfit/height_target.h).
// The first byte picks the reader: an OBJ, PLY or OFF mesh file, a PNG height
// map, or a formula; the rest is the file's bytes (or the formula's text).
// Each either gives a target that answers heights at a few points or throws
// InputError; anything else (another exception, a crash, a sanitizer report)
// is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/bestfit/height_target.h"
#include "core/input_error.h"

namespace {

std::string temporary_file(const std::string& extension, const uint8_t* data, size_t size) {
  const std::string path = "/tmp/voussoir-fuzz-" + std::to_string(getpid()) + extension;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

double check_heights(const voussoir::HeightTarget& target) {
  double sum = 0;
  for (const double x : {0.0, 0.37, 1.0})
    for (const double y : {0.0, 0.61, 1.0}) sum += target.height(x, y);
  return sum;
}

}  // namespace

int fuzz_target_readers(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const int reader = data[0] % 5;
  ++data, --size;
  std::string path;
  try {
    switch (reader) {
      case 0: case 1: case 2: {
        static const char* const extensions[] = {".obj", ".ply", ".off"};
        path = temporary_file(extensions[reader], data, size);
        check_heights(*voussoir::make_mesh_file_target(path));
        break;
      }
      case 3:
        path = temporary_file(".png", data, size);
        check_heights(*voussoir::make_image_target(path, {0, 0, 1, 1}, 1.0, 0.0));
        break;
      default:
        check_heights(*voussoir::make_formula_target(std::string(reinterpret_cast<const char*>(data), size), "fuzz"));
    }
  } catch (const voussoir::InputError&) {
  }
  if (!path.empty()) std::remove(path.c_str());
  return 0;
}

// tests/test_fuzz_regressions.cpp includes this file without the entry point.
#ifndef VOUSSOIR_FUZZ_NO_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return fuzz_target_readers(data, size); }
#endif
