#pragma once
// A regular file's bytes mapped read-only instead of read into a string.
//
// A scene of 100k vertices is 13 MB of text: read, it is 13 MB of fresh heap
// that the kernel zeroes (with transparent huge pages, 7 pages of 2 MB; see
// app/cli/process_heap.h) and then fills by copying from the page cache:
// `voussoir equilibrium` on the 103k-vertex grid took 7 % more wall time at
// its best and 13 % at its median (docs/compas.md). Mapped, the process reads
// the page cache's pages themselves. The mapping is followed by `padding`
// readable zero bytes (simdjson reads up to 64 bytes past the end of its input).
//
// A file truncated by another program while it is mapped: its pages past the
// new end would end the process with SIGBUS. A handler (installed with the
// first mapping, for the mappings alive) puts a zero page in their place, so
// the reader reads zeros, and check_unchanged() then throws an InputError naming
// the file; so it does when the file's size or modification time changed.

#include <sys/stat.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace voussoir {

class MappedFile {
 public:
  // The mapped file, or nullopt when it is not a regular file, is empty or
  // larger than `max_size`, or cannot be opened or mapped (or 16 mappings
  // are alive): the caller then reads it (read_input_file), which says why
  // it cannot.
  static std::optional<MappedFile> map(const std::string& path, size_t padding, size_t max_size);

  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&&) = delete;
  MappedFile(const MappedFile&) = delete;
  ~MappedFile();

  // The file's bytes; data()[size() .. size() + padding) are readable zeros.
  std::string_view text() const { return {data_, size_}; }

  // Call once the text has been read (and before reporting what was wrong
  // with it): InputError naming `path` when the file was truncated, grown or
  // written to since it was mapped.
  void check_unchanged(const std::string& path) const;

 private:
  MappedFile(const char* data, size_t size, size_t mapped, int fd, int slot, const struct stat& opened)
      : data_(data), size_(size), mapped_(mapped), fd_(fd), slot_(slot), opened_(opened) {}
  const char* data_ = nullptr;
  size_t size_ = 0, mapped_ = 0;  // mapped_: the whole mapping's length
  int fd_ = -1;                   // kept open to see the file's size and time afterwards
  int slot_ = -1;                 // its entry in the SIGBUS handler's table
  struct stat opened_ {};
};

}  // namespace voussoir
