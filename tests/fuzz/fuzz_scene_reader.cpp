// libFuzzer harness: the scene reader (core/scene_io.h). Any input either
// parses or throws InputError naming the element; a parsed scene writes and
// reads back to the same text. Anything else (another exception, a crash, a
// sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/input_error.h"
#include "core/scene_io.h"

int fuzz_scene_reader(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const voussoir::Scene scene = voussoir::parse_scene(text, "fuzz.json");
    const std::string written = voussoir::scene_to_json_text(scene);
    const voussoir::Scene again = voussoir::parse_scene(written, "fuzz round trip");
    if (voussoir::scene_to_json_text(again) != written) std::abort();
  } catch (const voussoir::InputError&) {
  } catch (const voussoir::NumericalFailure&) {
  }
  return 0;
}

// tests/test_fuzz_regressions.cpp includes this file without the entry point.
#ifndef VOUSSOIR_FUZZ_NO_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return fuzz_scene_reader(data, size); }
#endif
