#pragma once
// The name of a parameterised test from its text parameter (an example's
// path, say), so that a failure names its case: every character that is not
// a letter or a digit becomes '_'.
//   INSTANTIATE_TEST_SUITE_P(Examples, Suite, testing::Values("power/convex_vault"), test_support::ParamName());

#include <gtest/gtest.h>

#include <cctype>
#include <string>

namespace voussoir::test_support {

struct ParamName {
  template <class T>
  std::string operator()(const testing::TestParamInfo<T>& info) const {
    std::string name = std::string(info.param);
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
  }
};

}  // namespace voussoir::test_support
