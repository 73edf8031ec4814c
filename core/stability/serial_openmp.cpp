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
// Not with OpenBLAS built for OpenMP (openblas_get_parallel() == 2): its
// level-3 kernels split their work into a region and wait on each other's
// pieces, which one plain call would never finish.
extern "C" void GOMP_parallel(void (*fn)(void*), void* data, unsigned num_threads, unsigned flags) {
  static const auto omp_get_level_fn = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_level"));
  static const bool openmp_blas = [] {
    const auto parallel = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_parallel"));
    return parallel != nullptr && parallel() == 2;
  }();
  if (serial_scopes > 0 && !openmp_blas && (omp_get_level_fn == nullptr || omp_get_level_fn() == 0)) return fn(data);
  static const auto libgomp_parallel = reinterpret_cast<ParallelFunction>(dlsym(RTLD_NEXT, "GOMP_parallel"));
  if (libgomp_parallel == nullptr) return fn(data);  // no libgomp behind us: a team of one
  libgomp_parallel(fn, data, num_threads, flags);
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

// Compared by the object that holds each: in a shared library built with
// -fPIC, &GOMP_parallel would be whichever definition won, not this one.
bool SerialOpenMp::interposed() {
  static const bool ours = [] {
    Dl_info winner{}, this_object{};
    void* found = dlsym(RTLD_DEFAULT, "GOMP_parallel");
    return found != nullptr && dladdr(found, &winner) != 0 &&
           dladdr(reinterpret_cast<void*>(&active_levels), &this_object) != 0 &&
           winner.dli_fbase == this_object.dli_fbase;
  }();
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
