// Benchmark: where the time of a scene command's JSON goes (docs/compas.md).
//   bench_scene_json SCENE.json [REPEATS]
// Prints one line of seconds, each the minimum over REPEATS runs:
//   bytes read parse_scene solve serialise write
// read: the file into memory; parse_scene: the scene of the text (simdjson's
// parse, the scene's checks and arrays); solve: solve_scene_equilibrium;
// serialise: scene_to_json_text; write: the atomic write of that text (to
// SCENE.json.bench-out, removed after).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "core/scene_equilibrium.h"
#include "core/scene_io.h"

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_scene_json SCENE.json [REPEATS]\n");
    return 1;
  }
  const std::string path = argv[1], output = path + ".bench-out";
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  constexpr double kNone = std::numeric_limits<double>::infinity();
  double read = kNone, parse = kNone, solve = kNone, serialise = kNone, write = kNone;
  size_t bytes = 0;
  for (int r = 0; r < repeats; ++r) {
    auto start = std::chrono::steady_clock::now();
    const std::string text = voussoir::read_input_file(path);
    read = std::min(read, seconds_since(start));
    bytes = text.size();
    start = std::chrono::steady_clock::now();
    voussoir::Scene scene = voussoir::parse_scene(text, path);
    parse = std::min(parse, seconds_since(start));
    start = std::chrono::steady_clock::now();
    voussoir::solve_scene_equilibrium(scene, path);
    solve = std::min(solve, seconds_since(start));
    start = std::chrono::steady_clock::now();
    const std::string out = voussoir::scene_to_json_text(scene);
    serialise = std::min(serialise, seconds_since(start));
    start = std::chrono::steady_clock::now();
    voussoir::write_file_atomically(output, out);
    write = std::min(write, seconds_since(start));
  }
  std::remove(output.c_str());
  std::printf("%zu %.4f %.4f %.4f %.4f %.4f\n", bytes, read, parse, solve, serialise, write);
  return 0;
}
