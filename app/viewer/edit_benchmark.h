#pragma once
// `voussoir view SCENE --benchmark-frames N`: the editing frame rate while
// the central power circle's weight is dragged (Liu et al. 2013 Sec. 5
// falloff edit; +-50 % over 60 frames, so every frame changes all weights,
// re-solves and redraws every view). GL-free bookkeeping; the window loop
// calls it at fixed points of each frame.
//
// Two phases of N frames each:
//   1. throughput: frames as the viewer draws them (CPU and GPU overlap; no
//      glFinish), timed from the first frame's start to the last one's end;
//   2. parts: the same gesture with glFinish after drawing and after
//      presenting, so each part of the frame is timed on its own
//      (edit + solve + UI, build views, upload, draw, UI + present).
// Then prints two "benchmark:" lines and asks the window to quit.

#include <chrono>
#include <iosfwd>
#include <string>

namespace voussoir::viewer {

class EditSession;

class EditBenchmark {
 public:
  using Clock = std::chrono::steady_clock;
  explicit EditBenchmark(int frames) : frames_(frames) {}
  bool active() const { return frames_ > 0; }
  // Phase 2 times the parts: the window finishes GL work at the marks.
  bool timing_parts() const { return active() && frame_ >= frames_; }

  // The scripted drag for this frame (starts the drag on the first call).
  void edit(EditSession& session, double sigma);
  // Marks within a frame, in order; `build_ms` is ViewSet's own build time.
  void mark_edited() { edited_ = Clock::now(); }
  void mark_built(double build_ms) { built_ = Clock::now(), build_ms_ = build_ms; }
  void mark_drawn() { drawn_ = Clock::now(); }
  // End of the frame that started at `frame_start`; true when done (the
  // results are printed to `out` and the drag is ended).
  bool end_frame(Clock::time_point frame_start, EditSession& session, std::ostream& out);

 private:
  int frames_ = 0, frame_ = 0, vertex_ = -1;
  double base_weight_ = 0, solve_ms_ = 0;
  Clock::time_point throughput_start_, edited_, built_, drawn_;
  double throughput_ms_ = 0;
  double build_ms_ = 0, parts_[5] = {0, 0, 0, 0, 0};  // edit+solve+UI, build, upload, draw, UI+present
};

}  // namespace voussoir::viewer
