#include "core/bestfit/subtree_parallel_solve.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <queue>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define VOUSSOIR_SPIN_PAUSE() _mm_pause()
#else
#define VOUSSOIR_SPIN_PAUSE() std::this_thread::yield()
#endif

namespace voussoir {
namespace {

// Regions: a job counter tagged with the region's number, so that a thread
// claims job k of the region it read, never of a later one.
constexpr uint64_t kJobBits = 32;
constexpr uint64_t kJobMask = (uint64_t(1) << kJobBits) - 1;
// The helper spins this long for the next region before it sleeps: the
// passes of a projection leave tens of microseconds between solves.
constexpr auto kSpin = std::chrono::microseconds(60);

}  // namespace

struct SubtreeParallelSolve::Impl {
  const Eigen::SparseMatrix<double>& lower;
  Eigen::VectorXd inverse_diagonal;  // 1 / d, the factor Eigen multiplies by
  int n = 0;
  const int* outer = nullptr;
  const int* inner = nullptr;
  const double* values = nullptr;
  std::vector<int> top;                          // top rows, ascending
  std::vector<int> top_row_start, top_row_column;  // CSR of L restricted to the top rows
  std::vector<double> top_row_value;
  std::vector<std::vector<int>> jobs;            // columns of disjoint subtrees, ascending
  std::vector<int> subtree_end;                  // per column: end of its entries in its own subtree
  bool parallel = false;
  double top_share = 1;

  // The helper thread and the current region.
  mutable std::atomic<uint64_t> counter{0};  // region << kJobBits | next job
  mutable std::atomic<int> finished{0};
  mutable std::atomic<bool> sleeping{false}, stop{false};
  mutable int phase = 0;  // 0 forward, 1 backward
  mutable double* x = nullptr;
  mutable std::mutex mutex;
  mutable std::condition_variable wake;
  std::thread helper;

  Impl(const Eigen::SparseMatrix<double>& l, const Eigen::VectorXd& d) : lower(l), inverse_diagonal(d.size()) {
    for (Eigen::Index i = 0; i < d.size(); ++i) inverse_diagonal(i) = 1.0 / d(i);
  }

  void split(const SubtreeParallelSolveOptions& options);
  void forward_job(const std::vector<int>& columns, double* v) const {
    for (const int j : columns) {
      const double t = v[j];
      if (t != 0)  // Eigen's skip (the same operations)
        for (int p = outer[j]; p < subtree_end[j]; ++p) v[inner[p]] -= t * values[p];
    }
  }
  void backward_job(const std::vector<int>& columns, double* v) const {
    for (auto it = columns.rbegin(); it != columns.rend(); ++it) {
      const int i = *it;
      double t = inverse_diagonal[i] * v[i];  // D^-1 as Eigen applies it, between the two substitutions
      for (int p = outer[i]; p < outer[i + 1]; ++p) t -= values[p] * v[inner[p]];
      v[i] = t;
    }
  }
  void top_rows(double* v) const {
    for (size_t k = 0; k < top.size(); ++k) {
      const int i = top[k];
      double t = v[i];
      for (int p = top_row_start[k]; p < top_row_start[k + 1]; ++p) {
        const double c = v[top_row_column[static_cast<size_t>(p)]];
        if (c != 0) t -= c * top_row_value[static_cast<size_t>(p)];
      }
      v[i] = t;
    }
    for (auto it = top.rbegin(); it != top.rend(); ++it) {
      const int i = *it;
      double t = inverse_diagonal[i] * v[i];
      for (int p = outer[i]; p < outer[i + 1]; ++p) t -= values[p] * v[inner[p]];
      v[i] = t;
    }
  }
  void run_job(uint64_t job) const {
    if (phase == 0)
      forward_job(jobs[job], x);
    else
      backward_job(jobs[job], x);
  }
  // Claims and runs jobs of the current region until none is left; returns
  // the counter it last read (a region begun after it is a change from it).
  uint64_t take_jobs() const {
    uint64_t c = counter.load();
    while ((c & kJobMask) < jobs.size()) {
      if (counter.compare_exchange_weak(c, c + 1)) {
        run_job(c & kJobMask);
        finished.fetch_add(1);
        c = counter.load();
      }
    }
    return c;
  }
  void region(int which, double* v) const {
    phase = which, x = v;
    finished.store(0);
    counter.store(((counter.load() >> kJobBits) + 1) << kJobBits);
    if (sleeping.load()) {
      std::lock_guard<std::mutex> lock(mutex);
      wake.notify_one();
    }
    take_jobs();
    for (int spins = 0; finished.load() < static_cast<int>(jobs.size()); ++spins)
      if (spins < 4096) VOUSSOIR_SPIN_PAUSE(); else std::this_thread::yield();
  }
  void helper_loop() {
    for (;;) {
      const uint64_t seen = take_jobs();
      const auto spin_end = std::chrono::steady_clock::now() + kSpin;
      bool changed = false;
      for (int spins = 0; !changed && !stop.load(); ++spins) {
        changed = counter.load() != seen;
        if (!changed && spins % 64 == 63 && std::chrono::steady_clock::now() > spin_end) break;
        VOUSSOIR_SPIN_PAUSE();
      }
      if (stop.load()) return;
      if (changed) continue;
      std::unique_lock<std::mutex> lock(mutex);
      sleeping.store(true);
      wake.wait(lock, [&] { return stop.load() || counter.load() != seen; });
      sleeping.store(false);
      if (stop.load()) return;
    }
  }
};

// The elimination tree's parent of column j is its first row below the
// diagonal. Subtrees are cut from the top (the heaviest first, its root
// joining the serial top rows) until none holds more than
// largest_job_share of the rest, then split into two jobs of neighbouring subtrees.
void SubtreeParallelSolve::Impl::split(const SubtreeParallelSolveOptions& options) {
  std::vector<int> parent(static_cast<size_t>(n), -1);
  std::vector<double> work(static_cast<size_t>(n)), subtree(static_cast<size_t>(n));
  std::vector<std::vector<int>> children(static_cast<size_t>(n));
  std::vector<int> roots;
  double total = 0;
  for (int j = 0; j < n; ++j) {
    work[j] = 1 + outer[j + 1] - outer[j];
    subtree[j] += work[j];
    total += work[j];
    if (outer[j + 1] > outer[j]) {
      parent[j] = inner[outer[j]];
      subtree[parent[j]] += subtree[j];
      children[parent[j]].push_back(j);
    } else {
      roots.push_back(j);
    }
  }
  std::vector<bool> is_top(static_cast<size_t>(n), false);
  auto lighter = [&](int a, int b) { return subtree[a] < subtree[b]; };
  std::priority_queue<int, std::vector<int>, decltype(lighter)> candidates(lighter, roots);
  double top_work = 0;
  while (!candidates.empty() && subtree[candidates.top()] > options.largest_job_share * (total - top_work)) {
    const int r = candidates.top();
    candidates.pop();
    is_top[r] = true;
    top_work += work[r];
    for (const int c : children[r]) candidates.push(c);
    if (top_work > options.max_top_share * total) return;
  }
  top_share = top_work / total;
  std::vector<int> subtrees;
  for (; !candidates.empty(); candidates.pop()) subtrees.push_back(candidates.top());
  if (subtrees.size() < 2) return;
  // Two jobs of neighbouring subtrees (by their roots, so by index in a
  // postordered tree), half the work each: the threads then write to
  // separate stretches of the vector (jobs that interleave in memory shared
  // its cache lines and made two threads slower than one).
  std::sort(subtrees.begin(), subtrees.end());
  const double half = (total - top_work) / 2;
  std::vector<int> stack;
  double in_jobs = 0;
  jobs.resize(2);
  for (const int r : subtrees) {
    std::vector<int>& job = jobs[in_jobs < half ? 0 : 1];
    in_jobs += subtree[r];
    for (stack.assign(1, r); !stack.empty();) {
      const int j = stack.back();
      stack.pop_back();
      job.push_back(j);
      for (const int c : children[j]) stack.push_back(c);
    }
  }
  if (jobs[1].empty()) jobs.pop_back();
  for (std::vector<int>& job : jobs) std::sort(job.begin(), job.end());
  // A subtree column's own entries come first (ancestors ascend; the top ones are above its root).
  subtree_end.assign(static_cast<size_t>(n), 0);
  std::vector<int> row_count;
  std::vector<int> top_index(static_cast<size_t>(n), -1);
  for (int j = 0; j < n; ++j)
    if (is_top[j]) top_index[j] = static_cast<int>(top.size()), top.push_back(j);
  top_row_start.assign(top.size() + 1, 0);
  for (int j = 0; j < n; ++j) {
    int p = outer[j];
    while (p < outer[j + 1] && !is_top[inner[p]]) ++p;
    subtree_end[j] = p;
    for (; p < outer[j + 1]; ++p) ++top_row_start[static_cast<size_t>(top_index[inner[p]]) + 1];
  }
  for (size_t k = 0; k < top.size(); ++k) top_row_start[k + 1] += top_row_start[k];
  std::vector<int> fill(top_row_start.begin(), top_row_start.end() - 1);
  top_row_column.resize(static_cast<size_t>(top_row_start.back()));
  top_row_value.resize(top_row_column.size());
  for (int j = 0; j < n; ++j)  // columns ascending: each top row's entries in column order
    for (int p = subtree_end[j]; p < outer[j + 1]; ++p) {
      const size_t at = static_cast<size_t>(fill[static_cast<size_t>(top_index[inner[p]])]++);
      top_row_column[at] = j;
      top_row_value[at] = values[p];
    }
  parallel = true;
}

SubtreeParallelSolve::SubtreeParallelSolve(const Eigen::SparseMatrix<double>& lower, const Eigen::VectorXd& diagonal,
                                           const SubtreeParallelSolveOptions& options)
    : impl_(std::make_unique<Impl>(lower, diagonal)) {
  Impl& s = *impl_;
  s.n = static_cast<int>(lower.cols());
  s.outer = lower.outerIndexPtr();
  s.inner = lower.innerIndexPtr();
  s.values = lower.valuePtr();
  if (lower.rows() != lower.cols() || !lower.isCompressed() || s.inverse_diagonal.size() != s.n)
    throw std::invalid_argument("SubtreeParallelSolve: L must be square and compressed, with D of its size (L " +
                                std::to_string(lower.rows()) + " by " + std::to_string(lower.cols()) + ", D " +
                                std::to_string(diagonal.size()) + ")");
  if (s.n == 0 || s.n < options.min_rows) return;
  s.split(options);
  s.counter.store(s.jobs.size());  // no region yet: every job taken
  if (s.parallel && std::thread::hardware_concurrency() > 1) {
    try {
      s.helper = std::thread([&s] { s.helper_loop(); });
    } catch (const std::system_error&) {
      // No thread to be had: the jobs run on the calling thread.
    }
  }
}

SubtreeParallelSolve::~SubtreeParallelSolve() {
  Impl& s = *impl_;
  if (!s.helper.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.stop.store(true);
  }
  s.wake.notify_one();
  s.helper.join();
}

Eigen::VectorXd SubtreeParallelSolve::solve(const Eigen::VectorXd& rhs, int threads) const {
  const Impl& s = *impl_;
  if (rhs.size() != s.n)
    throw std::invalid_argument("SubtreeParallelSolve::solve: the right-hand side has " + std::to_string(rhs.size()) +
                                " rows, L " + std::to_string(s.n));
  Eigen::VectorXd x = rhs;
  if (!s.parallel) {  // one job of every column, no top rows
    double* v = x.data();
    for (int j = 0; j < s.n; ++j)
      if (v[j] != 0)
        for (int p = s.outer[j]; p < s.outer[j + 1]; ++p) v[s.inner[p]] -= v[j] * s.values[p];
    for (int i = s.n - 1; i >= 0; --i) {
      double t = s.inverse_diagonal[i] * v[i];
      for (int p = s.outer[i]; p < s.outer[i + 1]; ++p) t -= s.values[p] * v[s.inner[p]];
      v[i] = t;
    }
    return x;
  }
  if (threads > 1 && s.helper.joinable()) {
    s.region(0, x.data());
    s.top_rows(x.data());
    s.region(1, x.data());
  } else {
    for (const std::vector<int>& job : s.jobs) s.forward_job(job, x.data());
    s.top_rows(x.data());
    for (const std::vector<int>& job : s.jobs) s.backward_job(job, x.data());
  }
  return x;
}

bool SubtreeParallelSolve::parallel() const { return impl_->parallel; }
double SubtreeParallelSolve::top_share() const { return impl_->top_share; }
int SubtreeParallelSolve::jobs() const { return static_cast<int>(impl_->jobs.size()); }

}  // namespace voussoir
