// Faults around a running command (issue 18 item 4): kill -9 and Ctrl+C
// during a long bestfit, smooth or remesh, a full disk, two commands writing
// one output at once, an input that cannot be read or vanishes mid-read.
// Outputs are written through a temporary file and a rename
// (core/scene_io.h): whatever happens, an output is complete or absent, and
// no temporary file stays behind.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"
#include "tests/support/tna_grids.h"

namespace voussoir {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = VOUSSOIR_SOURCE_DIR;

using test_support::test_folder;

std::vector<std::string> names_in(const std::string& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string text_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A written scene without its timings (report "seconds" differ run to run).
std::string without_seconds(const std::string& text) {
  static const std::regex seconds("seconds\": [-+.0-9eE]+");
  return std::regex_replace(text, seconds, "seconds\": 0");
}

struct Child {
  pid_t pid = -1;
  std::string log;  // stdout and stderr
};

template <class Setup>
Child start(const std::vector<std::string>& arguments, const std::string& log, Setup before_exec) {
  return {test_support::start_voussoir(arguments, log, before_exec), log};
}
Child start(const std::vector<std::string>& arguments, const std::string& log) {
  return start(arguments, log, [] {});
}

struct Ended {
  int exit_code = -1;  // -1 when killed by a signal
  int signal = 0;
  std::string output;
};

Ended wait_for(const Child& child) {
  const int code = test_support::wait_voussoir(child.pid);
  Ended ended;
  if (code >= 0) ended.exit_code = code;
  else ended.signal = -code;
  ended.output = text_of(child.log);
  return ended;
}

// CPU seconds the process has used (utime + stime of /proc/PID/stat), or < 0
// once it has ended.
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t close = text.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(text.substr(close + 2));
  std::string state, field;
  rest >> state;
  if (state == "Z") return -1;
  for (int k = 0; k < 10; ++k) rest >> field;  // ppid ... cmajflt
  long utime = 0, stime = 0;
  rest >> utime >> stime;
  return double(utime + stime) / double(::sysconf(_SC_CLK_TCK));
}

// Waits until the child has computed for `seconds` of CPU time (well past
// reading its input); false when it ended first.
bool computing_for(const Child& child, double seconds) {
  for (int k = 0; k < 6000; ++k) {
    const double used = cpu_seconds(child.pid);
    if (used < 0) return false;
    if (used >= seconds) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Long runs of the three iterative commands (several seconds each here).
struct LongRun {
  const char* name;
  std::vector<std::string> arguments;  // the output is appended
};

std::vector<LongRun> long_runs() {
  return {
      {"bestfit", {"bestfit", kRoot + "/examples/bestfit/teaser.json", "--max-iterations", "100000"}},
      {"smooth",
       {"smooth", kRoot + "/examples/processing/fig5_spiky.json", "--iterations", "100000", "--tolerance", "1e-300"}},
      {"remesh",
       {"remesh", kRoot + "/examples/processing/fig6_grid.json", "--iterations", "100000", "--threshold", "1e-300",
        "--subdivision-levels", "6", "--anderson-memory", "0"}},
  };
}

class LongCommand : public ::testing::TestWithParam<LongRun> {};

// Starts the long run, sends `signal` once it computes, and returns how it
// ended and what its folder holds then.
struct Interrupted {
  Ended ended;
  std::vector<std::string> left;
};
Interrupted interrupt_long_run(const std::vector<std::string>& command, int signal) {
  const std::string folder = test_folder();
  std::vector<std::string> arguments = command;
  arguments.insert(arguments.end(), {"-o", folder + "/out.json"});
  const Child child = start(arguments, folder + ".log");
  Interrupted result;
  if (!computing_for(child, 0.5)) ADD_FAILURE() << "the command ended before the signal: " << text_of(child.log);
  ::kill(child.pid, signal);
  result.ended = wait_for(child);
  result.left = names_in(folder);
  fs::remove(child.log);
  return result;
}

// kill -9 cannot be caught: what protects the output is that it only appears
// by a rename of a complete temporary file.
TEST_P(LongCommand, KillNineLeavesNoOutput) {
  const Interrupted run = interrupt_long_run(GetParam().arguments, SIGKILL);
  EXPECT_EQ(run.ended.signal, SIGKILL);
  EXPECT_EQ(run.left, std::vector<std::string>{}) << run.ended.output;
}

TEST_P(LongCommand, CtrlCStopsWithAMessageAndExit130) {
  const Interrupted run = interrupt_long_run(GetParam().arguments, SIGINT);
  EXPECT_EQ(run.ended.exit_code, 130) << run.ended.output;
  EXPECT_NE(run.ended.output.find("voussoir: interrupted (Ctrl+C); stopped"), std::string::npos) << run.ended.output;
  EXPECT_EQ(run.left, std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(Faults, LongCommand, ::testing::ValuesIn(long_runs()),
                         [](const ::testing::TestParamInfo<LongRun>& info) { return std::string(info.param.name); });

TEST(Faults, SigtermStopsWithExit143) {
  const Interrupted run = interrupt_long_run(long_runs()[0].arguments, SIGTERM);
  EXPECT_EQ(run.ended.exit_code, 143) << run.ended.output;
  EXPECT_NE(run.ended.output.find("voussoir: terminated (SIGTERM); stopped"), std::string::npos) << run.ended.output;
  EXPECT_EQ(run.left, std::vector<std::string>{});
}

// A writer killed between creating its temporary file and the rename leaves
// "<output>.tmp-<pid>"; the next write of that output removes it (its
// process is gone), and leaves a live process's temporary alone.
TEST(Faults, TemporaryOfAKilledWriterIsRemovedByTheNextWrite) {
  const std::string folder = test_folder();
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const std::string output = folder + "/out.json";
  std::ofstream(output + ".tmp-" + std::to_string(gone)) << "{\"vertices\": [[0, 0";
  const std::string live = output + ".tmp-" + std::to_string(::getppid());
  std::ofstream(live) << "{";
  std::ofstream(folder + "/other.json.tmp-" + std::to_string(gone)) << "{";
  const Ended ended =
      wait_for(start({"equilibrium", kRoot + "/examples/square_vault.json", "-o", output}, folder + ".log"));
  ASSERT_EQ(ended.exit_code, 0) << ended.output;
  const std::vector<std::string> expected{"other.json.tmp-" + std::to_string(gone), "out.json",
                                          "out.json.tmp-" + std::to_string(::getppid())};
  EXPECT_EQ(names_in(folder), expected);
  EXPECT_NO_THROW(read_scene(output));
  fs::remove(folder + ".log");
}

// The output must fail mid-write: bigger than the room left.
const std::string kBigInput = kRoot + "/examples/square_vault.json";  // its solved scene is 82 kB

// A full disk for real: a 256 kB tmpfs, filled but for 8 kB, in a mount
// namespace of its own (unshare; skipped where namespaces are not allowed).
TEST(Faults, FullDiskFailsWithAMessageAndNoFile) {
  const std::string folder = test_folder();
  const std::string disk = folder + "/disk";
  fs::create_directory(disk);
  const std::string script =
      "mount -t tmpfs -o size=256k tmpfs " + disk + " || exit 99; head -c 253952 /dev/zero > " + disk +
      "/filler; " + test_support::voussoir_binary() + " equilibrium " + kBigInput + " -o " + disk + "/out.json; echo \"exit $?\"; ls -A " + disk;
  const Child child = start({}, folder + "/log", [&script] {
    const char* argv[] = {"unshare", "-m", "sh", "-c", script.c_str(), nullptr};
    if (::geteuid() != 0) argv[1] = "-rm";
    ::execvp("unshare", const_cast<char* const*>(argv));
    ::_exit(99);
  });
  const Ended ended = wait_for(child);
  if (ended.exit_code == 99) GTEST_SKIP() << "no tmpfs in a mount namespace here: " << ended.output;
  EXPECT_NE(ended.output.find("could not be written completely (No space left on device)"), std::string::npos)
      << ended.output;
  EXPECT_NE(ended.output.find("exit 2\n"), std::string::npos) << ended.output;
  // What the folder held after the failure: the filler only.
  EXPECT_TRUE(ended.output.size() >= 7 && ended.output.compare(ended.output.size() - 7, 7, "filler\n") == 0)
      << ended.output;
  EXPECT_EQ(ended.output.find("out.json."), std::string::npos) << ended.output;
}

// The same failure without a mount: a file-size limit (RLIMIT_FSIZE) makes
// the write fail part way (EFBIG instead of ENOSPC).
TEST(Faults, FileSizeLimitFailsWithAMessageAndNoFile) {
  const std::string folder = test_folder();
  const std::string output = folder + "/out/out.json";
  fs::create_directory(folder + "/out");
  const Child child = start({"equilibrium", kBigInput, "-o", output}, folder + "/log", [] {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{16384, 16384};
    ::setrlimit(RLIMIT_FSIZE, &limit);
  });
  const Ended ended = wait_for(child);
  EXPECT_EQ(ended.exit_code, 2) << ended.output;
  EXPECT_NE(ended.output.find(output + ": could not be written completely (File too large); nothing was written"),
            std::string::npos)
      << ended.output;
  EXPECT_EQ(names_in(folder + "/out"), std::vector<std::string>{});
}

// Two commands writing one output at once: the file at the end is one of
// the two complete outputs, never a mix, and no temporary file is left.
TEST(Faults, TwoWritersOfOneOutputLeaveOneCompleteFile) {
  const std::string folder = test_folder();
  const std::vector<std::string> inputs{kRoot + "/examples/square_vault.json", kRoot + "/examples/circular_vault.json"};
  std::vector<std::string> alone;
  for (size_t k = 0; k < inputs.size(); ++k) {
    const std::string output = folder + "/alone" + std::to_string(k) + ".json";
    ASSERT_EQ(wait_for(start({"equilibrium", inputs[k], "-o", output}, folder + "/log")).exit_code, 0);
    alone.push_back(without_seconds(text_of(output)));
    fs::remove(output);
  }
  ASSERT_NE(alone[0], alone[1]);
  const std::string output = folder + "/shared/out.json";
  fs::create_directory(folder + "/shared");
  for (int round = 0; round < 8; ++round) {
    const Child a = start({"equilibrium", inputs[0], "-o", output}, folder + "/log_a");
    const Child b = start({"equilibrium", inputs[1], "-o", output}, folder + "/log_b");
    const Ended first = wait_for(a), second = wait_for(b);
    ASSERT_EQ(first.exit_code, 0) << first.output;
    ASSERT_EQ(second.exit_code, 0) << second.output;
    const std::string written = without_seconds(text_of(output));
    EXPECT_TRUE(written == alone[0] || written == alone[1]) << "round " << round << ": a mixed or partial file";
    EXPECT_EQ(names_in(folder + "/shared"), std::vector<std::string>{"out.json"}) << "round " << round;
  }
}

// An input that fails while being read (EIO: /proc/self/mem at offset 0)
// is reported as such, not as a syntax error of a partial text.
TEST(Faults, InputThatFailsWhileReadIsReported) {
  const std::string folder = test_folder();
  const Ended ended =
      wait_for(start({"equilibrium", "/proc/self/mem", "-o", folder + "/out.json"}, folder + ".log"));
  EXPECT_EQ(ended.exit_code, 2) << ended.output;
  EXPECT_NE(ended.output.find("/proc/self/mem: could not be read to its end (Input/output error)"), std::string::npos)
      << ended.output;
  EXPECT_EQ(names_in(folder), std::vector<std::string>{});
  fs::remove(folder + ".log");
}

// An input without read permission (run as an unprivileged user when the
// tests run as root, since root reads any file).
TEST(Faults, UnreadableInputIsReported) {
  const std::string folder = test_folder();
  ::chmod(folder.c_str(), 0777);
  const std::string input = folder + "/in.json";
  fs::copy_file(kRoot + "/examples/square_vault.json", input);
  ::chmod(input.c_str(), 0000);
  const bool root = ::geteuid() == 0;
  if (root && ::access(test_support::voussoir_binary().c_str(), X_OK) != 0) GTEST_SKIP();
  const Ended ended = wait_for(start({"equilibrium", input, "-o", folder + "/out.json"}, folder + "/log", [root] {
    if (root && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(98);
  }));
  if (ended.exit_code == 98) GTEST_SKIP() << "cannot drop to an unprivileged user here";
  EXPECT_EQ(ended.exit_code, 2) << ended.output;
  EXPECT_NE(ended.output.find(input + ": cannot be opened for reading (fix: check the path and its permissions)"),
            std::string::npos)
      << ended.output;
  EXPECT_FALSE(fs::exists(folder + "/out.json"));
}

// An input whose writer vanishes mid-way (a pipe closed after half the
// scene): refused, naming the file and where the text stops; nothing written.
TEST(Faults, InputThatVanishesMidReadIsReported) {
  const std::string folder = test_folder();
  const std::string fifo = folder + "/in.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Child child = start({"equilibrium", fifo, "-o", folder + "/out.json"}, folder + ".log");
  const std::string scene = text_of(kRoot + "/examples/square_vault.json");
  {
    std::ofstream writer(fifo, std::ios::binary);
    writer << scene.substr(0, scene.size() / 2);
  }
  const Ended ended = wait_for(child);
  EXPECT_EQ(ended.exit_code, 2) << ended.output;
  EXPECT_NE(ended.output.find("voussoir: error: " + fifo + ": line "), std::string::npos) << ended.output;
  EXPECT_EQ(names_in(folder), std::vector<std::string>{"in.json"});
  fs::remove(folder + ".log");
}

// Whether the process `pid` has `path` open or mapped.
bool has_open(pid_t pid, const std::string& path) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", error))
    if (fs::read_symlink(entry.path(), error) == path) return true;
  return text_of("/proc/" + std::to_string(pid) + "/maps").find(path) != std::string::npos;
}

// Whether `pid` still runs (not ended, nor a zombie waiting for its parent).
bool running(pid_t pid) {
  const std::string stat = text_of("/proc/" + std::to_string(pid) + "/stat");
  const size_t close = stat.rfind(") ");
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] != 'Z';
}

// An input that another program truncates while the command reads it: refused,
// naming the file (exit 2), or read whole before the cut (exit 0, a whole
// output); never a crash (a mapped input ended the process with SIGBUS).
TEST(Faults, InputTruncatedWhileReadIsReportedNotACrash) {
  const std::string folder = test_folder();
  const std::string input = folder + "/in.json", output = folder + "/out.json";
  // 160,801 vertices, 11.5 MB: long enough to read that the cut comes mid-way.
  const Scene grid = test_support::ortho_grid_scene(400, 1, false, test_support::GridSupports::Boundary);
  write_scene(grid, input);
  const auto size = fs::file_size(input);
  const Child child = start({"equilibrium", input, "-o", output}, folder + ".log");
  const auto start_time = std::chrono::steady_clock::now();
  while (running(child.pid) && !has_open(child.pid, input) &&
         std::chrono::steady_clock::now() - start_time < std::chrono::seconds(20))
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  ASSERT_EQ(::truncate(input.c_str(), static_cast<off_t>(size / 2)), 0);
  const Ended ended = wait_for(child);
  EXPECT_EQ(ended.signal, 0) << "killed by signal " << ended.signal << ": " << ended.output;
  if (ended.exit_code == 2) {
    EXPECT_NE(ended.output.find("voussoir: error: " + input + ": "), std::string::npos) << ended.output;
    EXPECT_EQ(names_in(folder), std::vector<std::string>{"in.json"});
  } else {
    EXPECT_EQ(ended.exit_code, 0) << ended.output;
    EXPECT_EQ(read_scene(output).num_vertices(), grid.num_vertices());
  }
  std::printf("truncated mid-read: exit %d, %s\n", ended.exit_code,
              ended.output.substr(0, ended.output.find('\n')).c_str());
  fs::remove(folder + ".log");
}

// An input removed while the command runs does not matter: inputs are read
// whole before the work starts, so the run completes with a whole output.
TEST(Faults, InputRemovedDuringARunDoesNotAffectIt) {
  const std::string folder = test_folder();
  const std::string input = folder + "/in.json";
  fs::copy_file(kRoot + "/examples/bestfit/bumps.json", input);
  // A fit of about 2 s (1,854 vertices), so that it is still computing when the input goes.
  const Child child = start({"bestfit", input, "--spacing", "0.05", "--max-iterations", "300", "-o", folder + "/out.json"},
                            folder + ".log");
  ASSERT_TRUE(computing_for(child, 0.3));
  fs::remove(input);
  const Ended ended = wait_for(child);
  EXPECT_EQ(ended.exit_code, 0) << ended.output;
  EXPECT_EQ(names_in(folder), std::vector<std::string>{"out.json"});
  EXPECT_NO_THROW(read_scene(folder + "/out.json"));
  fs::remove(folder + ".log");
}

}  // namespace
}  // namespace voussoir
