#include "core/mapped_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <mutex>

#include "core/input_file.h"

namespace voussoir {
namespace {

// The live mappings the SIGBUS handler answers for: [begin, end) and whether
// a page of it was replaced by zeros. Slots are taken with a compare-exchange
// of `begin`, so the handler reads them without a lock.
struct Slot {
  std::atomic<std::uintptr_t> begin{0}, end{0};
  std::atomic<bool> replaced{false};
};
static_assert(std::atomic<std::uintptr_t>::is_always_lock_free, "the SIGBUS handler reads the slots without a lock");
constexpr int kSlots = 16;
Slot slots[kSlots];
std::uintptr_t page_size = 4096;
struct sigaction previous_handler {};

// A fault the kernel raised (si_code > 0) in a live mapping is a page the
// file no longer has: a zero page there, and the read goes on
// (check_unchanged reports it). mmap is not on POSIX's list of
// async-signal-safe calls, but on Linux it is a plain system call, and
// MAP_FIXED over the faulting page is the usual answer to this fault.
// Any other SIGBUS goes to the handler that was there before.
bool replace_faulting_page(const siginfo_t* info) {
  if (info->si_code <= 0) return false;  // sent by a process (kill), not a fault
  const auto at = reinterpret_cast<std::uintptr_t>(info->si_addr);
  for (Slot& slot : slots) {
    const std::uintptr_t begin = slot.begin.load(), end = slot.end.load();
    if (begin == 0 || at < begin || at >= end) continue;
    void* page = reinterpret_cast<void*>(at & ~(page_size - 1));
    if (::mmap(page, page_size, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0) == MAP_FAILED) return false;
    slot.replaced.store(true);
    return true;
  }
  return false;
}

void on_sigbus(int signal, siginfo_t* info, void* context) {
  const int saved_errno = errno;
  if (replace_faulting_page(info)) {
    errno = saved_errno;
    return;
  }
  if (previous_handler.sa_flags & SA_SIGINFO) {
    if (previous_handler.sa_sigaction) previous_handler.sa_sigaction(signal, info, context);
  } else if (previous_handler.sa_handler == SIG_IGN) {
    if (info->si_code > 0) {  // a fault cannot be ignored: the access would fault again forever
      ::signal(SIGBUS, SIG_DFL);
      ::raise(SIGBUS);
    }
  } else if (previous_handler.sa_handler == SIG_DFL) {
    // Delivered once this handler returns (SIGBUS is blocked until then).
    ::signal(SIGBUS, SIG_DFL);
    ::raise(SIGBUS);
  } else {
    previous_handler.sa_handler(signal);
  }
  errno = saved_errno;
}

void release_slot(int slot) {
  // `end` first: a handler reading the slot meanwhile sees an empty range.
  slots[slot].end.store(0);
  slots[slot].begin.store(0);
}

void install_handler() {
  static std::once_flag once;
  std::call_once(once, [] {
    page_size = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    struct sigaction action {};
    action.sa_sigaction = on_sigbus;
    action.sa_flags = SA_SIGINFO;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGBUS, &action, &previous_handler);
  });
}

int take_slot(std::uintptr_t begin, std::uintptr_t end) {
  for (int k = 0; k < kSlots; ++k) {
    std::uintptr_t free = 0;
    if (slots[k].begin.compare_exchange_strong(free, begin)) {
      slots[k].replaced.store(false);
      slots[k].end.store(end);
      return k;
    }
  }
  return -1;
}

}  // namespace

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
  install_handler();
  const size_t size = static_cast<size_t>(status.st_size);
  const size_t page = static_cast<size_t>(page_size);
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
  const auto begin = reinterpret_cast<std::uintptr_t>(base);
  const int slot = take_slot(begin, begin + file_pages);
  if (slot < 0) {
    ::munmap(base, mapped);
    ::close(fd);
    return std::nullopt;
  }
  // MAP_POPULATE: the page tables of the whole file in one call rather than
  // a fault every 64 KB as the parser reads on.
  void* text = ::mmap(base, file_pages, PROT_READ, MAP_PRIVATE | MAP_FIXED | MAP_POPULATE, fd, 0);
  if (text == MAP_FAILED) {
    release_slot(slot);
    ::munmap(base, mapped);
    ::close(fd);
    return std::nullopt;
  }
  return MappedFile(static_cast<const char*>(text), size, mapped, fd, slot, status);
}

void MappedFile::check_unchanged(const std::string& path) const {
  struct stat now {};
  const bool replaced = slot_ >= 0 && slots[slot_].replaced.load();
  if (!replaced && ::fstat(fd_, &now) == 0 && same_size_and_time(opened_, now)) return;
  if (replaced || now.st_size < opened_.st_size)
    throw_changed_while_read(path, "it was truncated below the " + std::to_string(size_) + " bytes it had when opened");
  throw_changed_while_read(path, how_file_changed(opened_, now));
}

MappedFile::MappedFile(MappedFile&& other) noexcept
    : data_(other.data_), size_(other.size_), mapped_(other.mapped_), fd_(other.fd_), slot_(other.slot_),
      opened_(other.opened_) {
  other.data_ = nullptr;
  other.mapped_ = 0;
  other.fd_ = -1;
  other.slot_ = -1;
}

MappedFile::~MappedFile() {
  if (slot_ >= 0) release_slot(slot_);
  if (data_ != nullptr) ::munmap(const_cast<char*>(data_), mapped_);
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace voussoir
