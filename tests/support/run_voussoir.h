#pragma once
// Runs the voussoir executable built with the tests (VOUSSOIR_BINARY) and
// returns its exit code and combined stdout + stderr, for end-to-end tests
// of the command line.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>

namespace voussoir::test_support {

struct CommandRun {
  int exit_code;       // -1 when the process did not exit normally (a crash)
  std::string output;  // stdout and stderr, interleaved
};

// arguments: everything after the executable, shell-quoted by the caller.
// VOUSSOIR_TEST_BINARY in the environment runs another build instead (e.g.
// main's, to see which cases a fix turns from failing to passing).
inline CommandRun run_voussoir(const std::string& arguments) {
  const char* other = std::getenv("VOUSSOIR_TEST_BINARY");
  const std::string command = std::string(other && *other ? other : VOUSSOIR_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string output;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

}  // namespace voussoir::test_support
