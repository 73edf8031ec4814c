#pragma once
// The command line's heap, set up once before any command runs.
//
// A command on a large network (the 103k-vertex COMPAS grid of
// docs/compas.md) touches about 130 MB: the file's text, simdjson's tape, the
// scene, the solver's arrays, the output's text. With glibc's defaults each
// block above 128 KB is a fresh mmap, given back at free, so every one of
// those pages is faulted in and zeroed anew (32,000 page faults, a third of
// the process's CPU time). Here blocks up to 32 MB (glibc's largest
// threshold) come from the main heap, which keeps what is freed for the next
// block, and the heap's first 512 MB is marked for transparent huge pages
// (2 MB pages: one fault where there were 512); threads share that heap.
// Outputs are the same. The cost:
// the process keeps its peak memory until it exits, resident memory grows in
// 2 MB steps, 512 MB of address space is reserved (it counts under strict
// overcommit or `ulimit -v`), and zeroing a huge page is sometimes slow on a
// loaded machine (docs/compas.md: the worst runs as well as the best). So the
// viewer, which runs for hours, does not call it (app/main.cpp).

namespace voussoir::cli {

// Call first in main(), before the big allocations. Harmless where malloc is
// not glibc's (a sanitizer's) or the heap cannot grow: it then changes nothing.
void prepare_process_heap();

}  // namespace voussoir::cli
