#include "core/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace voussoir {

std::optional<MappedFile> MappedFile::map(const std::string& path, size_t padding, size_t max_size) {
  // Only regular files: opening a FIFO (even to close it at once) would take
  // its writer's data from the reader that follows. O_NONBLOCK in case the
  // path becomes one between the two calls.
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0 || !S_ISREG(status.st_mode)) return std::nullopt;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return std::nullopt;
  if (::fstat(fd, &status) != 0 || !S_ISREG(status.st_mode) || status.st_size <= 0 ||
      static_cast<size_t>(status.st_size) > max_size) {
    ::close(fd);
    return std::nullopt;
  }
  const size_t size = static_cast<size_t>(status.st_size);
  const size_t page = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
  const size_t file_pages = (size + page - 1) / page * page;
  const size_t mapped = (size + padding + page - 1) / page * page;
  // Reserve the whole length as zero pages first, then map the file over its
  // start: the bytes after the file's end up to its last page are zeros too,
  // so the padding is readable wherever the file ends.
  void* base = ::mmap(nullptr, mapped, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (base == MAP_FAILED) {
    ::close(fd);
    return std::nullopt;
  }
  // MAP_POPULATE: the page tables of the whole file in one call rather than
  // a fault every 64 KB as the parser reads on.
  void* text = ::mmap(base, file_pages, PROT_READ, MAP_PRIVATE | MAP_FIXED | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (text == MAP_FAILED) {
    ::munmap(base, mapped);
    return std::nullopt;
  }
  return MappedFile(static_cast<const char*>(text), size, mapped);
}

MappedFile::MappedFile(MappedFile&& other) noexcept : data_(other.data_), size_(other.size_), mapped_(other.mapped_) {
  other.data_ = nullptr;
  other.mapped_ = 0;
}

MappedFile::~MappedFile() {
  if (data_ != nullptr) ::munmap(const_cast<char*>(data_), mapped_);
}

}  // namespace voussoir
