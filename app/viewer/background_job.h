#pragma once
// One long operation (a pipeline step) on a worker thread so the window
// stays responsive: the UI polls it each frame, shows elapsed time and the
// progress the job reports, and can cancel it. Cancelling drops the result
// (the engine's solvers are not interruptible; the thread finishes alone).

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/scene.h"

namespace voussoir::viewer {

class BackgroundJob {
 public:
  struct State {
    std::atomic<bool> done{false}, cancelled{false};
    std::atomic<float> progress{-1.f};  // < 0: unknown
    std::mutex mutex;
    bool success = false;
    std::string message;
    Scene result;
  };
  using Work = std::function<Scene(const Scene& input, State& state)>;

  ~BackgroundJob() {
    if (thread_.joinable()) thread_.join();
  }
  bool running() const { return state_ && !state_->done; }
  bool active() const { return state_ != nullptr; }
  const std::string& label() const { return label_; }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  float progress() const { return state_ ? state_->progress.load() : -1.f; }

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

  void cancel() {
    if (!state_) return;
    state_->cancelled = true;
    thread_.detach();  // its State is shared, so it may finish after we forget it
    state_.reset();
    message_ = label_ + " cancelled";
  }

  // When the job finished: moves its result out and returns true.
  bool collect(bool& success, Scene& result, std::string& message) {
    if (!state_ || !state_->done) return false;
    if (thread_.joinable()) thread_.join();
    std::lock_guard<std::mutex> lock(state_->mutex);
    success = state_->success;
    result = std::move(state_->result);
    message = state_->message;
    state_.reset();
    return true;
  }
  const std::string& last_message() const { return message_; }

 private:
  std::shared_ptr<State> state_;
  std::thread thread_;
  std::string label_, message_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace voussoir::viewer
