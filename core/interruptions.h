#pragma once
// Ctrl+C (SIGINT) and SIGTERM during a command: the process stops at once
// with a message and exit code 128 + signal (130 for Ctrl+C), except while
// outputs are being written: write_files_atomically defers the stop until
// its renames are done, so an interrupt leaves either every output complete
// or none, and never a temporary file.

namespace voussoir {

// Installs the handlers for SIGINT and SIGTERM (the command line calls it
// once, first; without it the signals keep their default action).
//   program: the name the message starts with, e.g. "voussoir"
void install_interrupt_handlers(const char* program);

// While one lives (on any thread), an interrupt is held back; when the last
// one ends, a held-back interrupt stops the process as above.
class DeferInterrupts {
 public:
  DeferInterrupts();
  ~DeferInterrupts();
  DeferInterrupts(const DeferInterrupts&) = delete;
  DeferInterrupts& operator=(const DeferInterrupts&) = delete;
};

}  // namespace voussoir
