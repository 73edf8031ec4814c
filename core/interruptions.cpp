#include "core/interruptions.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace voussoir {
namespace {

// Lock-free atomics only: the handler may read and write them.
std::atomic<int> g_deferring{0};
std::atomic<int> g_pending{0};
std::atomic<bool> g_installed{false};
const char* g_program = "voussoir";
bool g_terminal = false;  // stderr is a terminal: erase a progress line first

void say(const char* text) {
  // write(2) is async-signal-safe; its result has nowhere to go.
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, text, std::strlen(text));
}

[[noreturn]] void stop(int signal, bool after_writing) {
  if (g_terminal) say("\r\033[K");
  say(g_program);
  say(signal == SIGINT ? ": interrupted (Ctrl+C)" : ": terminated (SIGTERM)");
  say(after_writing ? " while writing; the outputs being written were completed first\n"
                    : "; stopped (outputs are written whole or not at all)\n");
  ::_exit(128 + signal);
}

void on_interrupt(int signal) {
  g_pending.store(signal);
  // Re-read after recording: a writer that ended in between would miss it.
  if (g_deferring.load() == 0) stop(signal, false);
}

}  // namespace

void install_interrupt_handlers(const char* program) {
  g_program = program;
  g_terminal = ::isatty(STDERR_FILENO) != 0;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  g_installed.store(true);
}

DeferInterrupts::DeferInterrupts() { g_deferring.fetch_add(1); }

DeferInterrupts::~DeferInterrupts() {
  if (g_deferring.fetch_sub(1) == 1 && g_installed.load()) {
    const int signal = g_pending.load();
    if (signal != 0) stop(signal, true);
  }
}

}  // namespace voussoir
