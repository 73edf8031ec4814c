#pragma once
// An input file's bytes, read whole with read(2) before it is parsed (pipes,
// the COMPAS readers, and scenes that cannot be mapped: read_scene maps a
// regular file, core/mapped_file.h). A regular file that
// changes while it is read (it ends before the size it had when opened, goes
// on past it, or its size or modification time differ afterwards) is an
// InputError naming it: text that is half the old file and half the new is
// neither.

#include <sys/stat.h>

#include <cstddef>
#include <functional>
#include <string>

namespace voussoir {

struct InputFileReading {
  size_t chunk_bytes = size_t(1) << 20;  // bytes asked of each read(2)
  // Test hook: called after each chunk with the bytes read so far (a test
  // changes the file there, as another program could).
  std::function<void(size_t bytes_read)> after_chunk;
};

// The bytes of a regular file or pipe of at most 4 GiB, with capacity for
// kInputPadding bytes after them (simdjson's padding: it parses the string
// without copying it); or InputError naming `path`: a device, a folder, a file
// that cannot be opened or read, a larger file, a regular file that changed
// while it was read.
constexpr size_t kInputPadding = 64;
// Regular files and pipes only, at most this many bytes: a device such as
// /dev/zero would be read until memory runs out.
constexpr size_t kMaxInputBytes = size_t(4) << 30;
std::string read_input_file(const std::string& path, const InputFileReading& reading = {});

// Shared with core/mapped_file.h, which checks a mapped file the same way:
// whether `now` has the size and modification time of `opened`; what changed
// in words; the InputError naming `path`.
bool same_size_and_time(const struct stat& opened, const struct stat& now);
std::string how_file_changed(const struct stat& opened, const struct stat& now);
[[noreturn]] void throw_changed_while_read(const std::string& path, const std::string& how);

}  // namespace voussoir
