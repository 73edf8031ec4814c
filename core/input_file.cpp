#include "core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include "core/input_error.h"

namespace voussoir {
namespace {

[[noreturn]] void too_large(const std::string& path) {
  throw InputError(path, "", "is larger than 4 GiB", "split the scene or give its form diagram at a coarser resolution");
}

[[noreturn]] void read_failed(const std::string& path, int error) {
  throw InputError(path, "", std::string("could not be read to its end (") + std::strerror(error) + ")",
                   "check that the file is still there and the disk is readable");
}

void refuse_type(const std::string& path, mode_t mode) {
  if (S_ISREG(mode) || S_ISFIFO(mode)) return;
  throw InputError(path, "", S_ISDIR(mode) ? "is a folder, not a regular file" : "is not a regular file",
                   "give the path of a scene file (.json)");
}

struct OpenFile {
  int fd;
  ~OpenFile() {
    if (fd >= 0) ::close(fd);
  }
};

// Up to `count` bytes into `out` (0 at the end), again after a signal.
size_t read_some(int fd, char* out, size_t count, const std::string& path) {
  for (;;) {
    const ssize_t got = ::read(fd, out, count);
    if (got >= 0) return static_cast<size_t>(got);
    if (errno != EINTR) read_failed(path, errno);
  }
}

// A regular file of opened.st_size bytes: exactly those, then its end, and
// the same size and modification time after them.
std::string read_regular(int fd, const struct stat& opened, const std::string& path, const InputFileReading& reading) {
  const size_t size = static_cast<size_t>(opened.st_size);
  std::string text;
  text.reserve(size + kInputPadding);
  text.resize(size);
  const size_t chunk = std::max<size_t>(reading.chunk_bytes, 1);
  for (size_t got = 0; got < size;) {
    const size_t n = read_some(fd, text.data() + got, std::min(chunk, size - got), path);
    if (n == 0) throw_changed_while_read(path, "it ended after " + std::to_string(got) + " of the " + std::to_string(size) +
                                  " bytes it had when opened");
    got += n;
    if (reading.after_chunk) reading.after_chunk(got);
  }
  char more = 0;
  if (read_some(fd, &more, 1, path) != 0)
    throw_changed_while_read(path, "it went on past the " + std::to_string(size) + " bytes it had when opened");
  struct stat after {};
  if (::fstat(fd, &after) != 0) read_failed(path, errno);
  if (!same_size_and_time(opened, after)) throw_changed_while_read(path, how_file_changed(opened, after));
  return text;
}

// A pipe: everything until its writer closes it.
std::string read_stream(int fd, const std::string& path, const InputFileReading& reading) {
  std::string text, chunk(std::clamp<size_t>(reading.chunk_bytes, 1, size_t(1) << 16), '\0');
  while (const size_t n = read_some(fd, chunk.data(), chunk.size(), path)) {
    text.append(chunk.data(), n);
    if (text.size() > kMaxInputBytes) too_large(path);
    if (reading.after_chunk) reading.after_chunk(text.size());
  }
  text.reserve(text.size() + kInputPadding);
  return text;
}

}  // namespace

bool same_size_and_time(const struct stat& opened, const struct stat& now) {
  return now.st_size == opened.st_size && now.st_mtim.tv_sec == opened.st_mtim.tv_sec &&
         now.st_mtim.tv_nsec == opened.st_mtim.tv_nsec;
}

std::string how_file_changed(const struct stat& opened, const struct stat& now) {
  if (now.st_size == opened.st_size) return "it was written to";
  return "its size went from " + std::to_string(opened.st_size) + " to " + std::to_string(now.st_size) + " bytes";
}

void throw_changed_while_read(const std::string& path, const std::string& how) {
  throw InputError(path, "", "changed while it was read (" + how + ")",
                   "read it once the program writing it has finished; a file written elsewhere and renamed into "
                   "place is never seen half-written");
}

std::string read_input_file(const std::string& path, const InputFileReading& reading) {
  struct stat status {};
  if (::stat(path.c_str(), &status) == 0) refuse_type(path, status.st_mode);
  // A FIFO blocks here until its writer opens it, as it should.
  const OpenFile file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) throw InputError(path, "", "cannot be opened for reading", "check the path and its permissions");
  if (::fstat(file.fd, &status) != 0) read_failed(path, errno);
  refuse_type(path, status.st_mode);  // the path may name something else by now
  // Size 0: a pipe, or a file such as /proc's whose size says nothing.
  if (!S_ISREG(status.st_mode) || status.st_size == 0) return read_stream(file.fd, path, reading);
  if (static_cast<std::uint64_t>(status.st_size) > kMaxInputBytes) too_large(path);
  return read_regular(file.fd, status, path, reading);
}

}  // namespace voussoir
