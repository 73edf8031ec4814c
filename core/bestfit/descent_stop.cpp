#include "core/bestfit/descent_stop.h"

#include <cmath>

namespace voussoir {

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::ConvergedGain: return "converged_gain";
    case StopReason::ConvergedHausdorff: return "converged_hausdorff";
    case StopReason::Stationary: return "stationary";
    case StopReason::Fitted: return "fitted";
    case StopReason::StepLimit: return "step_limit";
    case StopReason::CheckpointFallback: return "checkpoint_fallback";
    case StopReason::LoadsRanAway: return "loads_ran_away";
    case StopReason::RoseOverWindow: return "rose_over_window";
    case StopReason::Cancelled: return "cancelled";
    case StopReason::Failed: return "failed";
  }
  return "failed";
}

int mesh_step_budget(int free_vertices) {
  if (free_vertices <= kSmallMeshVertices) return kSmallMeshSteps;
  return static_cast<int>(std::ceil(kSmallMeshSteps * std::sqrt(double(free_vertices) / kSmallMeshVertices)));
}

bool is_converged(StopReason reason) {
  return reason == StopReason::ConvergedGain || reason == StopReason::ConvergedHausdorff ||
         reason == StopReason::Stationary || reason == StopReason::Fitted;
}

bool GainWindow::record(double value) {
  if (window_ <= 0) return false;
  values_.push_back(value);
  if (static_cast<int>(values_.size()) > window_ + 1) values_.pop_front();
  if (static_cast<int>(values_.size()) <= window_) return false;
  return values_.front() - values_.back() < relative_gain_ * values_.front();
}

bool GainWindow::rose() const {
  return window_ > 0 && static_cast<int>(values_.size()) > window_ && values_.back() > values_.front();
}

double GainWindow::gain() const {
  if (window_ <= 0 || static_cast<int>(values_.size()) <= window_ || !(values_.front() > 0)) return -1;
  return (values_.front() - values_.back()) / values_.front();
}

RunawayStop::Seen RunawayStop::record(int step, double energy) {
  last_step_ = step;
  if (!std::isfinite(energy)) return lowest_step_ < 0 ? Seen::Higher : Seen::RanAway;
  if (start_step_ < 0) start_step_ = step, start_ = energy;
  if (lowest_step_ < 0 || energy < lowest_) {
    lowest_ = energy;
    lowest_step_ = step;
    return Seen::Lowest;
  }
  // Only a state the descent settled into is one to fall back on: one at
  // least `factor` below the start's f. A start far from its own loads rises
  // first (the points vault 1.5 at spacing 0.1, issue 17: f 0.2 -> 159 in 10
  // steps, 0.034 at step 40; stopped there, the start was written, whose loads
  // never settle: exit 3; the oculus 0.2 at spacing 0.067 dipped 0.67 -> 0.47
  // and rose to 7.8: stopped at step 9, d_H 0.019, not stopped 0.0065).
  if (!(lowest_ * factor_ <= start_)) return Seen::Higher;
  return factor_ > 0 && energy > factor_ * lowest_ ? Seen::RanAway : Seen::Higher;
}

bool HausdorffStop::record(int step, const Eigen::MatrixX2d& plan, const Eigen::VectorXd& heights) {
  if (options_.hausdorff_every <= 0 || !options_.distance || step % options_.hausdorff_every != 0) return false;
  const double distance = options_.distance(plan, heights);
  const double previous = last_;
  last_ = distance;
  ++measurements_;
  return previous >= 0 && previous - distance < options_.hausdorff_gain * previous;
}

}  // namespace voussoir
