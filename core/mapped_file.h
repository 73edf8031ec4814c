#pragma once
// A regular file's bytes mapped read-only instead of read into a string.
//
// A scene of 100k vertices is 13 MB of text: read, it is 13 MB of fresh heap
// that the kernel zeroes (with transparent huge pages, 7 pages of 2 MB; see
// app/cli/process_heap.h) and then fills by copying from the page cache.
// Mapped, the process reads the page cache's pages themselves. The mapping
// is followed by `padding` readable zero bytes (simdjson reads up to 64
// bytes past the end of its input).
//
// A limit of mapping: a file truncated by another program while it is parsed
// ends the process with SIGBUS, where a read would have seen a short file.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace voussoir {

class MappedFile {
 public:
  // The mapped file, or nullopt when it is not a regular file, is empty or
  // larger than `max_size`, or cannot be opened or mapped: the caller then
  // reads it (read_input_file), which says why it cannot.
  static std::optional<MappedFile> map(const std::string& path, size_t padding, size_t max_size);

  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&&) = delete;
  MappedFile(const MappedFile&) = delete;
  ~MappedFile();

  // The file's bytes; data()[size() .. size() + padding) are readable zeros.
  std::string_view text() const { return {data_, size_}; }

 private:
  MappedFile(const char* data, size_t size, size_t mapped) : data_(data), size_(size), mapped_(mapped) {}
  const char* data_ = nullptr;
  size_t size_ = 0, mapped_ = 0;  // mapped_: the whole mapping's length
};

}  // namespace voussoir
