#pragma once
// When a best-fit descent stops, and why (Panozzo et al. 2013 Sec. 5.2: the
// descent on f(w) of Panozzo Eq. 18-20 runs until it converges; the paper names no
// test). A descent has converged when
//   - over the last `window` accepted steps f fell by less than
//     `relative_gain` of its value before them (converged_gain), or
//   - where d_H is measured during the descent (every `hausdorff_every`
//     steps, off by default: one measurement costs about as much as a whole
//     Panozzo Table 1 fit), d_H fell by less than `hausdorff_gain` of itself between
//     two measurements (converged_hausdorff), or
//   - no step along the descent direction lowers f (stationary), or
//   - f fell to round-off (fitted).
// Otherwise it ran out of steps (step_limit), was cancelled, or failed.

#include <Eigen/Core>
#include <deque>
#include <functional>

namespace voussoir {

enum class StopReason { ConvergedGain, ConvergedHausdorff, Stationary, Fitted, StepLimit, Cancelled, Failed };

// "converged_gain", "converged_hausdorff", "stationary", "fitted", "step_limit", "cancelled", "failed".
const char* stop_reason_name(StopReason reason);
bool is_converged(StopReason reason);

// d_H / diagonal of the surface (plan #V by 2, heights #V) to the target.
using DistanceOfSurface = std::function<double(const Eigen::MatrixX2d& plan, const Eigen::VectorXd& heights)>;

struct DescentStopOptions {
  int window = 50;              // accepted steps the gain of f is measured over (0: no such test)
  double relative_gain = 3e-3;  // converged when f fell by less than this fraction over the window
  int hausdorff_every = 0;      // steps between d_H measurements (0: none)
  double hausdorff_gain = 1e-2; // converged when d_H fell by less than this fraction since the last one
  DistanceOfSurface distance;   // measures d_H (needed when hausdorff_every > 0)
};

// The relative gain of a decreasing sequence (f after each accepted step)
// over its last `window` values.
class GainWindow {
 public:
  GainWindow(int window, double relative_gain) : window_(window), relative_gain_(relative_gain) {}
  // Records a value; true once `window` values after the first lowered it
  // by less than relative_gain of the value `window` steps back.
  bool record(double value);
  void clear() { values_.clear(); }
  // (value `window` steps back - last) / value `window` steps back; -1 before that many values.
  double gain() const;

 private:
  int window_;
  double relative_gain_;
  std::deque<double> values_;
};

// d_H of the iterate every `hausdorff_every` accepted steps, and the test
// on its gain; does nothing when options.hausdorff_every <= 0.
class HausdorffStop {
 public:
  explicit HausdorffStop(const DescentStopOptions& options) : options_(options) {}
  // Call after every accepted step; true when d_H has stopped falling.
  bool record(int step, const Eigen::MatrixX2d& plan, const Eigen::VectorXd& heights);
  int measurements() const { return measurements_; }
  double last() const { return last_; }  // -1 before the first measurement

 private:
  const DescentStopOptions& options_;
  int measurements_ = 0;
  double last_ = -1;
};

}  // namespace voussoir
