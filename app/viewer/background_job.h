#pragma once
// One long operation (a pipeline step) on a worker thread so the window
// stays responsive: the UI polls it each frame and shows the progress and
// stage the job reports. Cancel asks the job to stop: the solvers check
// (core/progress.h) between iterations and return, the result is dropped,
// and the scene stays as it was.

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/progress.h"
#include "core/scene.h"

namespace voussoir::viewer {

// How a job ended.
enum class JobOutcome { Succeeded, Cancelled, Failed };

class BackgroundJob {
 public:
  struct State {
    std::atomic<bool> done{false}, cancelled{false};
    std::atomic<float> progress{-1.f};  // < 0: unknown
    std::mutex mutex;
    std::string stage;
    bool success = false;
    std::string message;
    Scene result;
    // The callback a solver reports to: records progress and stage, and
    // returns false once Cancel was pressed.
    ProgressCallback callback() {
      return [this](double fraction, const std::string& what) {
        progress = float(fraction);
        std::lock_guard<std::mutex> lock(mutex);
        stage = what;
        return !cancelled.load();
      };
    }
  };
  using Work = std::function<Scene(const Scene& input, State& state)>;

  ~BackgroundJob() {
    if (state_) state_->cancelled = true;
    if (thread_.joinable()) thread_.join();
  }
  bool running() const { return state_ && !state_->done; }
  bool active() const { return state_ != nullptr; }
  bool cancelling() const { return state_ && state_->cancelled && !state_->done; }
  const std::string& label() const { return label_; }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  float progress() const { return state_ ? state_->progress.load() : -1.f; }
  std::string stage() const {
    if (!state_) return {};
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->stage;
  }

  void start(const std::string& label, Scene input, Work work) {
    if (running()) return;
    if (thread_.joinable()) thread_.join();
    label_ = label;
    start_ = std::chrono::steady_clock::now();
    state_ = std::make_shared<State>();
    auto state = state_;
    thread_ = std::thread([state, input = std::move(input), work = std::move(work)] {
      try {
        Scene out = work(input, *state);
        std::lock_guard<std::mutex> lock(state->mutex);
        state->result = std::move(out);
        state->success = true;
      } catch (const std::exception& error) {
        std::lock_guard<std::mutex> lock(state->mutex);
        state->message = error.what();
      }
      state->done = true;
    });
  }

  // Asks the job to stop; collect() then reports it as cancelled.
  void cancel() {
    if (state_) state_->cancelled = true;
  }

  // When the job finished: moves its result out (on success) and returns true.
  // A cancelled job's message is "cancelled", followed by what the solver said
  // when it stopped (": ... cancelled by the user ..."), if it threw.
  bool collect(JobOutcome& outcome, Scene& result, std::string& message) {
    if (!state_ || !state_->done) return false;
    if (thread_.joinable()) thread_.join();
    std::lock_guard<std::mutex> lock(state_->mutex);
    outcome = state_->cancelled ? JobOutcome::Cancelled : state_->success ? JobOutcome::Succeeded : JobOutcome::Failed;
    if (outcome == JobOutcome::Succeeded) result = std::move(state_->result);
    message = !state_->cancelled    ? state_->message
              : state_->message.empty() ? std::string("cancelled")
                                        : "cancelled: " + state_->message;
    state_.reset();
    return true;
  }

 private:
  std::shared_ptr<State> state_;
  std::thread thread_;
  std::string label_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace voussoir::viewer
