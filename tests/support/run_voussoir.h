#pragma once
// Runs the voussoir executable built with the tests (VOUSSOIR_BINARY) and
// returns its exit code and combined stdout + stderr, for end-to-end tests
// of the command line.

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace voussoir::test_support {

struct CommandRun {
  int exit_code;       // -1 when the process did not exit normally (a crash)
  std::string output;  // stdout and stderr, interleaved
};

// The executable the tests run: VOUSSOIR_TEST_BINARY in the environment runs
// another build instead (e.g. main's, to see which cases a fix turns from
// failing to passing, or the sanitized one of scripts/sanitize.sh).
inline std::string voussoir_binary() {
  const char* other = std::getenv("VOUSSOIR_TEST_BINARY");
  return other && *other ? other : VOUSSOIR_BINARY;
}

// arguments: everything after the executable, shell-quoted by the caller.
inline CommandRun run_voussoir(const std::string& arguments) {
  const std::string command = voussoir_binary() + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string output;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// Starts voussoir with `words` (no shell), stdout and stderr going to the file
// `log`; `before_exec` runs in the child first (limits, an identity). Returns
// the child's pid, for kill() and wait_voussoir().
template <class Setup>
pid_t start_voussoir(const std::vector<std::string>& words, const std::string& log, Setup before_exec) {
  std::vector<std::string> all{voussoir_binary()};
  all.insert(all.end(), words.begin(), words.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    before_exec();
    std::vector<char*> argv;
    for (std::string& word : all) argv.push_back(word.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}
inline pid_t start_voussoir(const std::vector<std::string>& words, const std::string& log) {
  return start_voussoir(words, log, [] {});
}

// Waits for a started voussoir: its exit code, or minus the signal that ended it.
inline int wait_voussoir(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

}  // namespace voussoir::test_support
