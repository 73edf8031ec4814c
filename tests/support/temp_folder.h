#pragma once
// A fresh folder for the running test, TempDir()/voussoir_<suite>_<test>_<pid>,
// so that parallel ctest jobs and builds of other worktrees never share a path.
// It is removed when its test passes (or is skipped) and kept, to look into, when it fails.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace voussoir::test_support {

namespace detail {
class RemoveFolderWhenTestPasses : public testing::EmptyTestEventListener {
 public:
  std::string folder;
  void OnTestEnd(const testing::TestInfo& test) override {
    if (!folder.empty() && !test.result()->Failed()) {
      std::error_code ignored;
      std::filesystem::remove_all(folder, ignored);
    }
    folder.clear();
  }
};

// Registered once per program; GoogleTest owns (and deletes) the listener.
inline RemoveFolderWhenTestPasses& folder_remover() {
  static RemoveFolderWhenTestPasses* remover = [] {
    auto* listener = new RemoveFolderWhenTestPasses;
    testing::UnitTest::GetInstance()->listeners().Append(listener);
    return listener;
  }();
  return *remover;
}
}  // namespace detail

// The running test's folder, created empty on the first call of each test.
inline std::string test_folder() {
  const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
  std::string folder = "voussoir_" + std::string(test->test_suite_name()) + "_" + test->name() + "_" +
                       std::to_string(getpid());
  for (char& c : folder)
    if (c == '/') c = '_';  // parameterised names hold a slash
  const std::string path = (std::filesystem::path(testing::TempDir()) / folder).string();
  detail::RemoveFolderWhenTestPasses& remover = detail::folder_remover();
  if (remover.folder != path) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
    remover.folder = path;
  }
  return path;
}

// `name` in the running test's folder.
inline std::string test_path(const std::string& name) { return (std::filesystem::path(test_folder()) / name).string(); }

}  // namespace voussoir::test_support
