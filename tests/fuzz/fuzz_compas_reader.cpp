// libFuzzer harness: the COMPAS form-diagram reader and writer
// (core/compas/compas_form_import.h, compas_form_export.h). Any input either
// imports or throws InputError; an imported scene reads back as a scene, and
// when it exports (or is refused with InputError) the export imports again to
// the same scene text. Anything else (another exception, a crash, a sanitizer
// report) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/compas/compas_form_export.h"
#include "core/compas/compas_form_import.h"
#include "core/input_error.h"
#include "core/scene_io.h"

int fuzz_compas_reader(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  voussoir::Scene scene;
  try {
    scene = voussoir::parse_compas_form_diagram(text, "fuzz.json");
  } catch (const voussoir::InputError&) {
    return 0;
  }
  const std::string scene_text = voussoir::scene_to_json_text(scene);
  try {
    voussoir::parse_scene(scene_text, "fuzz scene");
  } catch (const voussoir::InputError&) {
    std::abort();  // import wrote a scene the reader refuses
  }
  std::string exported;
  try {
    exported = voussoir::compas_text_from_scene(scene, "fuzz scene");
  } catch (const voussoir::InputError&) {
    return 0;
  }
  try {
    const voussoir::Scene again =
        voussoir::parse_compas_form_diagram(exported, "fuzz export");
    if (voussoir::scene_to_json_text(again) != scene_text) std::abort();
  } catch (const voussoir::InputError&) {
    std::abort();  // an export that does not import
  }
  return 0;
}

// tests/test_fuzz_regressions.cpp includes this file without the entry point.
#ifndef VOUSSOIR_FUZZ_NO_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return fuzz_compas_reader(data, size); }
#endif
