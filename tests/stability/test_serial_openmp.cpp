// SerialOpenMp (core/stability/serial_openmp.h): in its scope a parallel
// region runs its body once, on the calling thread; outside it, and on
// other threads meanwhile, libgomp's team as usual.

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "core/stability/serial_openmp.h"

extern "C" void GOMP_parallel(void (*fn)(void*), void* data, unsigned num_threads, unsigned flags);

namespace voussoir {
namespace {

struct Calls {
  std::atomic<int> count{0}, on_caller{0};
  std::thread::id caller = std::this_thread::get_id();
};

void region_body(void* data) {
  auto* calls = static_cast<Calls*>(data);
  ++calls->count;
  if (std::this_thread::get_id() == calls->caller) ++calls->on_caller;
}

// A `#pragma omp parallel num_threads(threads)` region, as GCC emits it.
int region_calls(unsigned threads, int* on_caller = nullptr) {
  Calls calls;
  GOMP_parallel(region_body, &calls, threads, 0);
  if (on_caller) *on_caller = calls.on_caller;
  return calls.count;
}

TEST(SerialOpenMp, ARegionInItsScopeRunsOnceOnTheCallingThread) {
  // The test program, like voussoir, links CHOLMOD, so its GOMP_parallel is
  // ours, unless this CHOLMOD was built without OpenMP.
  if (!SerialOpenMp::interposed()) GTEST_SKIP() << "GOMP_parallel is not this program's";
  int on_caller = 0;
  {
    const SerialOpenMp serial;
    EXPECT_EQ(region_calls(4, &on_caller), 1);
    EXPECT_EQ(on_caller, 1);
    {
      const SerialOpenMp nested;
      EXPECT_EQ(region_calls(4), 1);
    }
    EXPECT_EQ(region_calls(4), 1);
  }
  // Out of scope: libgomp's team of 4.
  EXPECT_EQ(region_calls(4, &on_caller), 4);
  EXPECT_EQ(on_caller, 1);
}

TEST(SerialOpenMp, OtherThreadsKeepTheirTeams) {
  if (!SerialOpenMp::interposed()) GTEST_SKIP() << "GOMP_parallel is not this program's";
  const SerialOpenMp serial;
  int other = 0;
  std::thread([&] { other = region_calls(3); }).join();
  EXPECT_EQ(other, 3);
  EXPECT_EQ(region_calls(3), 1);
}

}  // namespace
}  // namespace voussoir
