#pragma once
// The refusal of a bad document by both of a reader's parsers (nlohmann's DOM
// and simdjson's, core/nlohmann_view.h): each must throw InputError naming
// `source`, with the same message.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/input_error.h"

namespace voussoir::test_support {

//   readers: [0] reads through nlohmann's DOM, [1] through simdjson's
//   shown:   the document, quoted in the failure when a reader accepts it
// Returns the first reader's message.
inline std::string same_refusal(const std::function<void()> (&readers)[2], const std::string& source,
                                const std::string& shown) {
  std::string messages[2];
  for (int reader = 0; reader < 2; ++reader) {
    try {
      readers[reader]();
      ADD_FAILURE() << "no error from reader " << reader << " for " << shown.substr(0, 200);
    } catch (const InputError& error) {
      EXPECT_EQ(error.source(), source);
      messages[reader] = error.what();
    }
  }
  EXPECT_EQ(messages[1], messages[0]);
  return messages[0];
}

}  // namespace voussoir::test_support
