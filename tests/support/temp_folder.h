#pragma once
// A fresh folder for the running test, TempDir()/voussoir_<suite>_<test>_<pid>,
// so that parallel ctest jobs and builds of other worktrees never share a path.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace voussoir::test_support {

// Created empty on the first call of each test; `name` appended gives a path in it.
inline std::string test_path(const std::string& name) {
  const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
  std::string folder = "voussoir_" + std::string(test->test_suite_name()) + "_" + test->name() + "_" +
                       std::to_string(getpid());
  for (char& c : folder)
    if (c == '/') c = '_';  // parameterised names hold a slash
  const std::filesystem::path path = std::filesystem::path(testing::TempDir()) / folder;
  static std::string made;
  if (made != path.string()) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
    made = path.string();
  }
  return (path / name).string();
}

}  // namespace voussoir::test_support
