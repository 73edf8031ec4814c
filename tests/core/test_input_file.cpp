// read_input_file (core/input_file.h): a file's bytes whole, with simdjson's
// padding after them, or an InputError naming the file when it changes while
// it is read: truncated, grown or written over. The test hook changes the
// file between two chunks, where another program could. MappedFile
// (core/mapped_file.h): a mapped file truncated under its reader reads as
// zeros past the cut instead of ending the process with SIGBUS, and is then
// reported.

#include "core/input_file.h"

#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <optional>
#include <string_view>
#include <string>

#include "core/input_error.h"
#include "core/mapped_file.h"
#include "core/scene_io.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

// A file of `size` bytes (a repeating pattern), dated an hour back so that a
// write during the test changes its modification time whatever the clock's
// resolution.
std::string make_file(const std::string& name, size_t size) {
  const std::string path = test_support::test_path(name);
  std::string text(size, ' ');
  for (size_t k = 0; k < size; ++k) text[k] = static_cast<char>('a' + k % 26);
  std::ofstream(path, std::ios::binary) << text;
  struct timespec times[2];
  ::clock_gettime(CLOCK_REALTIME, &times[0]);
  times[0].tv_sec -= 3600;
  times[1] = times[0];
  EXPECT_EQ(::utimensat(AT_FDCWD, path.c_str(), times, 0), 0);
  return path;
}

// The message of read_input_file's InputError ("" when none was thrown).
std::string refusal(const std::string& path, const InputFileReading& reading) {
  try {
    read_input_file(path, reading);
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), path);
    return error.what();
  }
  return "";
}

TEST(InputFile, ReadsEveryByteWithThePaddingAfterThem) {
  for (const size_t size : {size_t(1), size_t(4095), size_t(4096), size_t(100000)}) {
    const std::string path = make_file("whole.txt", size);
    std::ifstream in(path, std::ios::binary);
    const std::string expected((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    InputFileReading reading;
    reading.chunk_bytes = 1000;
    int chunks = 0;
    reading.after_chunk = [&chunks](size_t) { ++chunks; };
    const std::string text = read_input_file(path, reading);
    EXPECT_EQ(text, expected) << size;
    EXPECT_GE(text.capacity(), text.size() + kInputPadding) << size;
    EXPECT_EQ(chunks, static_cast<int>((size + 999) / 1000)) << size;
  }
}

// The refusal of a file of `size` bytes read in chunks of 1000 that `change`
// alters once `at` bytes are read.
template <class Change>
std::string refusal_when_changed(const std::string& name, size_t size, size_t at, Change change) {
  const std::string path = make_file(name, size);
  InputFileReading reading;
  reading.chunk_bytes = 1000;
  reading.after_chunk = [&](size_t got) {
    if (got == at) change(path);
  };
  const std::string message = refusal(path, reading);
  EXPECT_EQ(message.find(path + ": changed while it was read ("), 0u) << message;
  return message;
}

TEST(InputFile, TruncatedWhileReadIsRefused) {
  const std::string message = refusal_when_changed("cut.txt", 10000, 1000, [](const std::string& path) {
    ASSERT_EQ(::truncate(path.c_str(), 5000), 0);
  });
  EXPECT_NE(message.find("(it ended after 5000 of the 10000 bytes it had when opened)"), std::string::npos) << message;
}

TEST(InputFile, GrownWhileReadIsRefused) {
  const std::string message = refusal_when_changed("grown.txt", 3000, 1000, [](const std::string& path) {
    std::ofstream(path, std::ios::binary | std::ios::app) << "more";
  });
  EXPECT_NE(message.find("(it went on past the 3000 bytes it had when opened)"), std::string::npos) << message;
}

// Written over in place, at the same size: only its modification time says so.
TEST(InputFile, WrittenOverWhileReadIsRefused) {
  const std::string message = refusal_when_changed("over.txt", 3000, 1000, [](const std::string& path) {
    const int fd = ::open(path.c_str(), O_WRONLY);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::pwrite(fd, "XYZ", 3, 2500), 3);
    ::close(fd);
  });
  EXPECT_NE(message.find("(it was written to)"), std::string::npos) << message;
}

// Cut to nothing after the whole file was read, before its end was seen.
TEST(InputFile, TruncatedAfterTheLastChunkIsRefused) {
  const std::string message = refusal_when_changed("late.txt", 2000, 2000, [](const std::string& path) {
    ASSERT_EQ(::truncate(path.c_str(), 0), 0);
  });
  EXPECT_NE(message.find("(its size went from 2000 to 0 bytes)"), std::string::npos) << message;
}

// A regular file whose size says 0 is read to its end: empty when it is
// empty, its whole text when it is one of /proc's (size 0, text on read).
TEST(InputFile, SizeZeroFilesAreReadToTheirEnd) {
  EXPECT_EQ(read_input_file(make_file("empty.txt", 0)), "");
  struct stat status {};
  ASSERT_EQ(::stat("/proc/self/status", &status), 0);
  ASSERT_TRUE(S_ISREG(status.st_mode));
  ASSERT_EQ(status.st_size, 0);
  InputFileReading reading;
  reading.chunk_bytes = 64;  // several reads
  const std::string text = read_input_file("/proc/self/status", reading);
  EXPECT_EQ(text.rfind("Name:", 0), 0u) << text.substr(0, 40);
  EXPECT_GT(text.size(), reading.chunk_bytes);
  EXPECT_NE(text.find("\nPid:"), std::string::npos);
  EXPECT_GE(text.capacity(), text.size() + kInputPadding);
}

TEST(InputFile, FoldersAndDevicesAreRefused) {
  const std::string folder = test_support::test_folder();
  EXPECT_NE(refusal(folder, {}).find(folder + ": is a folder, not a regular file"), std::string::npos);
  EXPECT_NE(refusal("/dev/zero", {}).find("/dev/zero: is not a regular file"), std::string::npos);
  const std::string missing = folder + "/missing.json";
  EXPECT_NE(refusal(missing, {}).find(missing + ": cannot be opened for reading"), std::string::npos);
}

// The message of check_unchanged's InputError ("" when none was thrown).
std::string mapped_refusal(const MappedFile& file, const std::string& path) {
  try {
    file.check_unchanged(path);
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), path);
    return error.what();
  }
  return "";
}

// Every byte, as the parser reads them.
size_t sum_of(std::string_view text) {
  size_t sum = 0;
  for (const char c : text) sum += static_cast<unsigned char>(c);
  return sum;
}

TEST(MappedFile, TruncatedWhileMappedReadsZerosAndIsRefused) {
  const std::string path = make_file("mapped.txt", 40000);
  const std::optional<MappedFile> file = MappedFile::map(path, kInputPadding, kMaxInputBytes);
  ASSERT_TRUE(file);
  EXPECT_EQ(mapped_refusal(*file, path), "");
  const std::string_view text = file->text();
  const size_t whole = sum_of(text);
  ASSERT_EQ(::truncate(path.c_str(), 5000), 0);
  // Without the handler this read would end the process with SIGBUS.
  size_t head = 0;
  for (size_t k = 0; k < 5000; ++k) head += static_cast<unsigned char>(text[k]);
  EXPECT_LT(sum_of(text), whole);
  EXPECT_EQ(text[20000], '\0');  // a page past the cut: zeros
  EXPECT_EQ(text[39999], '\0');
  EXPECT_GE(sum_of(text), head);
  const std::string message = mapped_refusal(*file, path);
  EXPECT_NE(message.find(path + ": changed while it was read (it was truncated below the 40000 bytes"),
            std::string::npos)
      << message;
}

TEST(MappedFile, WrittenOverWhileMappedIsRefused) {
  const std::string path = make_file("mapped_over.txt", 3000);
  const std::optional<MappedFile> file = MappedFile::map(path, kInputPadding, kMaxInputBytes);
  ASSERT_TRUE(file);
  const int fd = ::open(path.c_str(), O_WRONLY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::pwrite(fd, "XYZ", 3, 100), 3);
  ::close(fd);
  EXPECT_NE(mapped_refusal(*file, path).find(path + ": changed while it was read (it was written to)"),
            std::string::npos);
}

// A SIGBUS outside the live mappings still ends the process (the handler
// hands it to the one before it: the default action, or a sanitizer's report).
TEST(MappedFile, OtherBusErrorsStillEndTheProcess) {
  const std::string path = make_file("other.txt", 40000);
  { const std::optional<MappedFile> installs = MappedFile::map(path, kInputPadding, kMaxInputBytes); }
  EXPECT_EXIT(
      {
        const int fd = ::open(path.c_str(), O_RDONLY);
        const auto* bytes = static_cast<const volatile char*>(::mmap(nullptr, 40000, PROT_READ, MAP_SHARED, fd, 0));
        if (::truncate(path.c_str(), 0) != 0) ::_exit(0);  // not cut: the test fails
        std::printf("%d\n", bytes[30000]);
        ::_exit(0);
      },
      [](int status) { return !(WIFEXITED(status) && WEXITSTATUS(status) == 0); }, "");
}

// A SIGBUS sent by a process (kill -BUS) is not a fault in a mapping: it
// ends the process too, rather than being swallowed by the handler.
TEST(MappedFile, BusErrorSentByAProcessStillEndsIt) {
  const std::string path = make_file("sent.txt", 4000);
  { const std::optional<MappedFile> installs = MappedFile::map(path, kInputPadding, kMaxInputBytes); }
  EXPECT_EXIT(
      {
        ::raise(SIGBUS);
        ::_exit(0);
      },
      [](int status) { return !(WIFEXITED(status) && WEXITSTATUS(status) == 0); }, "");
}

}  // namespace
}  // namespace voussoir
