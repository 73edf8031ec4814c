#pragma once
// What a fuzz_commands input means (tests/fuzz/fuzz_commands.cpp): the first
// byte picks the command; the text up to the first NUL is its options (split
// on white space); the rest is the input scene. Shared by the harness, which
// runs the command in process, and tests/test_fuzz_regressions.cpp, which runs
// the voussoir executable on the same command line.
//
// The iteration and sample counts are capped (the fuzzed words for them are
// dropped and small values given) so that one input runs in well under a
// second. Left out: view and render (OpenGL) and simulate (seconds per run).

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
      {"bestfit", true, {"--max-iterations", "--spacing"}, {"--max-iterations", "2", "--spacing", "0.5"}},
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

struct DecodedInput {
  const FuzzedCommand* command = nullptr;  // null for an empty input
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
