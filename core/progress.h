#pragma once
// Progress and cancellation of long computations (best-fit, smoothing,
// remeshing): the viewer's worker thread reports it in a progress bar, and
// its Cancel button answers false.
//
// A solver calls the callback between iterations with the fraction done
// (0..1; < 0 when unknown) and the stage it is in. The callback returns
// false to ask for a stop: the solver then returns at the next iteration
// boundary with success = false, cancelled = true and cancelled_message(),
// leaving its input untouched (scene-level jobs write nothing).

#include <functional>
#include <string>

namespace voussoir {

using ProgressCallback = std::function<bool(double fraction, const std::string& stage)>;

// Calls `progress` when set; true to go on.
inline bool report_progress(const ProgressCallback& progress, double fraction, const std::string& stage) {
  return !progress || progress(fraction, stage);
}

// What a cancelled solver says; the result's `cancelled` flag is what callers test.
inline const char* cancelled_message() { return "cancelled by the user"; }

}  // namespace voussoir
