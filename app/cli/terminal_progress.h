#pragma once
// A progress line on the terminal for long commands (core/progress.h): when
// stderr is a terminal, "bestfit: descent 47% (3.1 s)" rewritten in place at
// most five times a second and erased when the command ends; otherwise
// nothing (scripts and logs get no carriage returns).

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "core/progress.h"

namespace voussoir::cli {

class TerminalProgress {
 public:
  explicit TerminalProgress(std::string command) : command_(std::move(command)) {}
  ~TerminalProgress() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
  }
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  // The callback to hand to a solver; empty when stderr is not a terminal.
  ProgressCallback callback() {
    if (!isatty(fileno(stderr))) return nullptr;
    return [this](double fraction, const std::string& stage) {
      const auto now = std::chrono::steady_clock::now();
      if (shown_ && now - last_ < std::chrono::milliseconds(200)) return true;
      last_ = now;
      shown_ = true;
      const double seconds = std::chrono::duration<double>(now - start_).count();
      if (fraction >= 0)
        std::fprintf(stderr, "\r\033[K%s: %s %3.0f%% (%.1f s)", command_.c_str(), stage.c_str(), 100 * fraction, seconds);
      else
        std::fprintf(stderr, "\r\033[K%s: %s (%.1f s)", command_.c_str(), stage.c_str(), seconds);
      std::fflush(stderr);
      return true;
    };
  }

 private:
  std::string command_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_;
  bool shown_ = false;
};

}  // namespace voussoir::cli
