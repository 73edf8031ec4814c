#pragma once
// What a fuzz_commands input means (tests/fuzz/fuzz_commands.cpp): the first
// byte picks the command; the text up to the first NUL is its options (split
// on white space); the rest is the input scene. Shared by the harness, which
// runs the command in process, and tests/test_fuzz_regressions.cpp, which runs
// the voussoir executable on the same command line.
//
// The harness, not the product, caps the work of an input so that one runs
// in well under a second under the sanitizers: the iteration and sample
// counts on the command line (the fuzzed words for them are dropped and small
// values given: best-fit's d_H sampling, 400 samples per diagonal by default,
// was 99 % of a best-fit seed's 16 s), and the size of the scene (inputs past
// the limits of `scene_within_caps` are skipped, not run). Left out: view and
// render (OpenGL) and simulate (seconds per run).

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace voussoir::fuzz {

struct FuzzedCommand {
  const char* name;
  bool takes_input;                 // an INPUT positional (pattern takes a kind among its options)
  std::vector<std::string> capped;  // options whose fuzzed values are dropped...
  std::vector<std::string> caps;    // ...and given these instead
};

inline const std::vector<FuzzedCommand>& fuzzed_commands() {
  static const std::vector<FuzzedCommand> list = {
      {"equilibrium", true, {}, {}},
      {"smooth", true, {"--iterations"}, {"--iterations", "2"}},
      {"remesh", true, {"--iterations", "--subdivision-levels"}, {"--iterations", "2", "--subdivision-levels", "1"}},
      {"edit", true, {}, {}},
      {"form-diagram", true, {"--samples", "--target-vertices", "--edge-length"},
       {"--samples", "300", "--target-vertices", "30"}},
      {"bestfit", true, {"--max-iterations", "--spacing", "--hausdorff-divisions"},
       {"--max-iterations", "2", "--spacing", "0.5", "--hausdorff-divisions", "20"}},
      {"export", true, {}, {}},
      {"from-weights", true, {}, {}},
      {"fit-weights", true, {}, {}},
      {"weights-from-reciprocal", true, {}, {}},
      {"blocks", true, {"--field-samples"}, {"--field-samples", "200"}},
      {"stand", true, {}, {}},
      {"horizontal", true, {"--max-iterations"}, {"--max-iterations", "20"}},
      {"vertical", true, {}, {}},
      {"import-compas", true, {}, {}},
      {"export-compas", true, {}, {}},
      {"pattern", false, {"--n", "--nx", "--ny", "--fans", "--hoops", "--parallels"}, {}},
  };
  return list;
}

// Scene sizes the harness runs: at most 500 vertices; a best-fit domain of
// at most 16 x 16 cells, or, sampled at the capped --spacing 0.5, at most 12
// plan units across (about 1,200 vertices). Text that is not JSON, or
// nests deeper than 64 levels, is run as it is: the reader refuses it at once.
inline bool scene_within_caps(const std::string& scene) {
  using json = nlohmann::json;
  const json::parser_callback_t shallow = [](int depth, json::parse_event_t, json&) { return depth <= 64; };
  const json document = json::parse(scene, shallow, false);
  if (!document.is_object()) return true;
  const auto count = [](const json& array) { return array.is_array() ? array.size() : 0; };
  if (document.contains("vertices") && count(document["vertices"]) > 500) return false;
  if (!document.contains("bestfit") || !document["bestfit"].is_object()) return true;
  const json& block = document["bestfit"];
  if (!block.contains("domain") || !block["domain"].is_object()) return true;
  const json& domain = block["domain"];
  double cells = 1, extent = 0;
  if (domain.contains("cells") && domain["cells"].is_array())
    for (const json& n : domain["cells"]) cells *= n.is_number() ? std::abs(n.get<double>()) : 1;
  // The largest coordinate difference among the corners of the domain's rectangle and loops, or its disk's diameter.
  double low = 0, high = 0;
  bool first = true;
  std::vector<const json*> stack;
  for (const char* key : {"rectangle", "outer", "holes"})
    if (domain.contains(key)) stack.push_back(&domain[key]);
  if (domain.contains("disk") && domain["disk"].is_array() && domain["disk"].size() == 3 && domain["disk"][2].is_number())
    high = 2 * std::abs(domain["disk"][2].get<double>()), first = false;
  while (!stack.empty()) {
    const json* value = stack.back();
    stack.pop_back();
    if (value->is_number()) {
      const double x = value->get<double>();
      low = first ? x : std::min(low, x), high = first ? x : std::max(high, x), first = false;
    }
    if (value->is_structured())
      for (const json& element : *value) stack.push_back(&element);
  }
  extent = high - low;
  return cells <= 256 && std::isfinite(extent) && extent <= 12;
}

struct DecodedInput {
  const FuzzedCommand* command = nullptr;  // null for an empty input or a scene past the caps
  std::vector<std::string> words;          // the command line after "voussoir"
  std::string scene;                       // the bytes to write to `input`
};

// The command line of a fuzz input, reading `input` and writing into `folder`.
// A seed's bytes are its command's index, its options, a NUL and its scene.
inline DecodedInput decode_command_input(const uint8_t* data, size_t size, const std::string& input,
                                         const std::string& folder) {
  DecodedInput decoded;
  if (size < 1) return decoded;
  const FuzzedCommand& command = fuzzed_commands()[data[0] % fuzzed_commands().size()];
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const size_t split = rest.find('\0');
  if (split != std::string::npos) decoded.scene = rest.substr(split + 1);
  if (!scene_within_caps(decoded.scene)) return decoded;
  decoded.command = &command;
  decoded.words.push_back(command.name);
  if (command.takes_input) decoded.words.push_back(input);
  const bool mesh_output = std::string(command.name) == "export";
  decoded.words.insert(decoded.words.end(), {"-o", folder + (mesh_output ? "/out.glb" : "/out.json")});
  std::istringstream in(rest.substr(0, split));
  std::string word;
  bool skip_value = false;
  for (int count = 0; in >> word && count < 16; ++count) {
    bool capped = false;
    for (const std::string& option : command.capped) capped = capped || word.rfind(option, 0) == 0;
    if (skip_value || capped) {
      skip_value = capped && word.find('=') == std::string::npos;
      continue;
    }
    decoded.words.push_back(word);
  }
  decoded.words.insert(decoded.words.end(), command.caps.begin(), command.caps.end());
  if (std::string(command.name) == "export-compas") decoded.words.insert(decoded.words.end(), {"--force", folder + "/force.json"});
  return decoded;
}

}  // namespace voussoir::fuzz

namespace voussoir::fuzz {

// The index byte of a command's name (seeds start with it); -1 if unknown.
inline int command_index(const std::string& name) {
  for (size_t k = 0; k < fuzzed_commands().size(); ++k)
    if (name == fuzzed_commands()[k].name) return static_cast<int>(k);
  return -1;
}

}  // namespace voussoir::fuzz
