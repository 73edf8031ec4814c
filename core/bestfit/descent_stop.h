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
// Otherwise it ran out of steps (step_limit), was cancelled, or failed; or
// (moving-plan) f rose over the window (rose_over_window: the line search
// holds the loads, so the steps it accepts can raise f under their own); or
// the loads ran away (loads_ran_away): f of a state under the loads of its
// own surface rose above runaway_factor x the lowest such f of the descent,
// because a descent that holds the loads within a step can walk towards a
// surface that its own weight makes diverge (docs/bestfit.md, "Loads that run
// away"); it then returns that lowest state.

#include <Eigen/Core>
#include <deque>
#include <functional>
#include <string>

namespace voussoir {

enum class StopReason {
  ConvergedGain, ConvergedHausdorff, Stationary, Fitted, StepLimit, CheckpointFallback, LoadsRanAway, RoseOverWindow,
  Cancelled, Failed
};

// "converged_gain", "converged_hausdorff", "stationary", "fitted", "step_limit", "checkpoint_fallback",
// "loads_ran_away", "rose_over_window", "cancelled", "failed".
const char* stop_reason_name(StopReason reason);
bool is_converged(StopReason reason);

// What every descent reports; each method's result adds its own figures.
struct DescentOutcome {
  bool success = false;
  bool cancelled = false;  // options.progress returned false
  std::string message;     // why it failed
  int iterations = 0;      // accepted steps
  StopReason stop_reason = StopReason::Failed;
  double window_gain = -1;  // relative gain of f over the last stop.window steps (-1: fewer steps)
};

// The step budget of a descent on a mesh with this many unsupported
// vertices when none is given: kSmallMeshSteps up to kSmallMeshVertices, then
// growing as the square root of the vertex count (L-BFGS needs about
// sqrt(condition number) more steps, and the condition number of K grows as
// 1 / spacing^2, i.e. with #V): kSmallMeshSteps x sqrt(V_U / kSmallMeshVertices).
// A descent that converges earlier ends there (converged_gain). The constant
// lets the reachable targets converge (630-5200 steps at 330-900 unsupported
// vertices; docs/bestfit.md, "Held edges released at a stall").
constexpr int kSmallMeshSteps = 1500;
constexpr int kSmallMeshVertices = 100;
int mesh_step_budget(int free_vertices);

// d_H / diagonal of the surface (plan #V by 2, heights #V) to the target.
using DistanceOfSurface = std::function<double(const Eigen::MatrixX2d& plan, const Eigen::VectorXd& heights)>;

struct DescentStopOptions {
  int window = 50;              // accepted steps the gain of f is measured over (0: no such test)
  double relative_gain = 3e-3;  // converged when f fell by less than this fraction over the window
  int hausdorff_every = 0;      // steps between d_H measurements (0: none)
  double hausdorff_gain = 1e-2; // converged when d_H fell by less than this fraction since the last one
  DistanceOfSurface distance;   // measures d_H (needed when hausdorff_every > 0)
  // The loads ran away when f under a state's own loads exceeds this many
  // times the lowest such f so far (0: no such test). On the corner vault of
  // issue 17 f went 2.9e-3 -> 0.69 -> 1e11 within 100 steps; no bundled
  // example rises by more than 9.7 % above its lowest (docs/bestfit.md).
  double runaway_factor = 10;
};

// The lowest f of a descent's states under their own loads, and the test that
// the loads have run away from it (f above runaway_factor x the lowest, or not
// finite), once the lowest is `factor` times below the first f recorded (the
// start's); before that only f not finite.
class RunawayStop {
 public:
  explicit RunawayStop(double factor) : factor_(factor) {}
  enum class Seen { Lowest, Higher, RanAway };
  Seen record(int step, double energy);
  int lowest_step() const { return lowest_step_; }  // -1 before the first record
  double lowest() const { return lowest_; }
  int last_step() const { return last_step_; }  // the step last recorded (-1: none)

 private:
  double factor_;
  int lowest_step_ = -1, last_step_ = -1, start_step_ = -1;
  double lowest_ = 0, start_ = 0;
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
  // The last value above the one `window` steps back (false before that many values).
  bool rose() const;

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
