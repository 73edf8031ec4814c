#pragma once
// OpenMP regions on the calling thread alone, without libgomp's team: while
// a SerialOpenMp lives, a parallel region the thread opens outside any other
// runs its body as a plain call. CHOLMOD 3.0.14's supernodal factorisation
// opens a region of a fixed 4 threads for every supernode and every update
// of one (about 5,000 per factorisation of the 1,214-block vault's normal
// equations, mostly with the `if` clause false); even a team of one costs a
// futex system call and a team allocation each, 10-15 % of its LP, and 4
// threads on this 2-core machine cost more than the loops. docs/stability.md.
// Internal to core/stability.

namespace voussoir {

// Other threads are not affected (the setting is the thread's), nor regions
// nested in an enclosing one (those go to libgomp, which runs them on one
// thread). The process's GOMP_parallel is this library's when the executable
// exports it (it does when linked against a library that calls it, such as
// CHOLMOD); otherwise OpenMP's max-active-levels is set to 0 for as long as
// any SerialOpenMp lives (counted under a mutex), which libgomp keeps once
// for the process: other threads' regions then run on one thread too.
class SerialOpenMp {
 public:
  SerialOpenMp();
  ~SerialOpenMp();
  SerialOpenMp(const SerialOpenMp&) = delete;
  SerialOpenMp& operator=(const SerialOpenMp&) = delete;

  // True when GOMP_parallel is this library's (regions become plain calls).
  static bool interposed();
};

}  // namespace voussoir
