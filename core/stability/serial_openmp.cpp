#include "core/stability/serial_openmp.h"

#include <dlfcn.h>

#include <mutex>

namespace {

// Depth of SerialOpenMp scopes on this thread.
thread_local int serial_scopes = 0;

using ParallelFunction = void (*)(void (*)(void*), void*, unsigned, unsigned);

}  // namespace

// GCC's entry for `#pragma omp parallel` (libgomp, GOMP_4.0): the region's
// outlined body fn(data) on every thread of a new team. In a SerialOpenMp
// scope outside any region the body is called here, once: with no team,
// omp_get_num_threads() is 1 and omp_get_thread_num() 0, so a static loop
// covers its whole range, as on a team of one.
extern "C" void GOMP_parallel(void (*fn)(void*), void* data, unsigned num_threads, unsigned flags) {
  static const auto level = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_level"));
  if (serial_scopes > 0 && level != nullptr && level() == 0) return fn(data);
  static const auto libgomp = reinterpret_cast<ParallelFunction>(dlsym(RTLD_NEXT, "GOMP_parallel"));
  libgomp(fn, data, num_threads, flags);
}

namespace voussoir {
namespace {

// The fallback: max-active-levels 0 while any scope lives, process-wide.
struct ActiveLevels {
  int (*get)() = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
  void (*set)(int) = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
  std::mutex mutex;
  int holders = 0, saved = 0;
  bool found() const { return get != nullptr && set != nullptr; }
};

// Looked up once: a lookup per factorisation and solve was 1 % of the barrier.
ActiveLevels& active_levels() {
  static ActiveLevels levels;
  return levels;
}

}  // namespace

bool SerialOpenMp::interposed() {
  static const bool ours = dlsym(RTLD_DEFAULT, "GOMP_parallel") == reinterpret_cast<void*>(&GOMP_parallel);
  return ours;
}

SerialOpenMp::SerialOpenMp() {
  ++serial_scopes;
  if (interposed() || !active_levels().found()) return;
  ActiveLevels& levels = active_levels();
  const std::lock_guard<std::mutex> lock(levels.mutex);
  if (levels.holders++ == 0) {
    levels.saved = levels.get();
    levels.set(0);
  }
}

SerialOpenMp::~SerialOpenMp() {
  --serial_scopes;
  if (interposed() || !active_levels().found()) return;
  ActiveLevels& levels = active_levels();
  const std::lock_guard<std::mutex> lock(levels.mutex);
  if (--levels.holders == 0) levels.set(levels.saved);
}

}  // namespace voussoir
