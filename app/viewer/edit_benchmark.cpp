#include "app/viewer/edit_benchmark.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "app/viewer/edit_session.h"

namespace voussoir::viewer {
namespace {

double ms_between(EditBenchmark::Clock::time_point a, EditBenchmark::Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

void EditBenchmark::edit(EditSession& session, double sigma) {
  if (!active() || !session.geometry().has_weights()) return;
  if (vertex_ < 0) {
    vertex_ = central_unsupported_vertex(session.geometry());
    if (vertex_ < 0) return;
    base_weight_ = session.scene().weights[vertex_];
    session.begin_weight_drag(vertex_);
  }
  const double phase = 2 * M_PI * (frame_ + 1) / 60.0;
  session.drag_weight(base_weight_ * (1.0 + 0.5 * std::sin(phase)), sigma);
  solve_ms_ += session.status().milliseconds;
}

bool EditBenchmark::end_frame(Clock::time_point frame_start, EditSession& session, std::ostream& out) {
  if (!active() || vertex_ < 0) return false;
  const Clock::time_point now = Clock::now();
  if (frame_ == 0) throughput_start_ = frame_start;
  if (frame_ == frames_ - 1) throughput_ms_ = ms_between(throughput_start_, now);
  if (frame_ >= frames_) {
    const double views_ms = ms_between(edited_, built_);
    parts_[0] += ms_between(frame_start, edited_);
    parts_[1] += std::min(build_ms_, views_ms);
    parts_[2] += views_ms - std::min(build_ms_, views_ms);
    parts_[3] += ms_between(built_, drawn_);
    parts_[4] += ms_between(drawn_, now);
  }
  if (++frame_ < 2 * frames_) return false;
  const double frames = frames_;
  double parts_total = 0;
  for (double part : parts_) parts_total += part;
  out << "benchmark: " << session.geometry().num_vertices() << " vertices, " << frames_ << " edit frames, mean frame "
      << throughput_ms_ / frames << " ms (" << 1000.0 * frames / throughput_ms_ << " fps), mean solve "
      << solve_ms_ / (2 * frames) << " ms, solver: " << session.status().solver << "\n"
      << "benchmark: per frame, each part finished before the next (" << parts_total / frames
      << " ms in all): edit+solve+UI " << parts_[0] / frames << " ms, build views " << parts_[1] / frames
      << " ms, upload " << parts_[2] / frames << " ms, draw views (with buffer fills) " << parts_[3] / frames
      << " ms, UI+present " << parts_[4] / frames << " ms" << std::endl;
  session.end_weight_drag();
  return true;
}

}  // namespace voussoir::viewer
