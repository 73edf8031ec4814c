// The JSON text Voussoir writes (core/json_text.h): shortest round-trip
// doubles that stay doubles, the one-line arrays of scalars, and write ->
// read -> write giving the same bytes.

#include "core/json_text.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

namespace voussoir {
namespace {

std::string number_text(double x) {
  std::string out;
  append_json_number(out, x);
  return out;
}

TEST(JsonText, DoublesAreShortestAndStayDoubles) {
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(2.0), "2.0");
  EXPECT_EQ(number_text(0.0), "0.0");
  EXPECT_EQ(number_text(-0.0), "-0.0");
  EXPECT_EQ(number_text(1e-7), "1e-07");
  EXPECT_EQ(number_text(1e21), "1e+21");
  EXPECT_EQ(number_text(7.352000000000001), "7.352000000000001");
  EXPECT_EQ(number_text(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "null");
  for (const double x : {2.0, 1e7, -3.0, 1e300}) EXPECT_TRUE(nlohmann::json::parse(number_text(x)).is_number_float()) << x;
}

TEST(JsonText, EveryDoubleReadsBackBitForBit) {
  std::mt19937_64 random(16);
  for (int k = 0; k < 20000; ++k) {
    uint64_t bits = random();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string text = number_text(x);
    const double back = nlohmann::json::parse(text).get<double>();
    EXPECT_EQ(std::memcmp(&back, &x, sizeof x), 0) << text;
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
  }
}

TEST(JsonText, ScalarArraysOnOneLineOthersOneElementALine) {
  const nlohmann::json value = nlohmann::json::parse(
      R"({"b": [1, 2.5, "x", true, null], "a": {"rows": [[0, 1], [2, 3]], "empty": [], "none": {}}, "k": -4})");
  std::string out;
  append_json(out, value, 0);
  EXPECT_EQ(out,
            "{\n"
            " \"a\": {\n"
            "  \"empty\": [],\n"
            "  \"none\": {},\n"
            "  \"rows\": [\n"
            "   [0, 1],\n"
            "   [2, 3]\n"
            "  ]\n"
            " },\n"
            " \"b\": [1, 2.5, \"x\", true, null],\n"
            " \"k\": -4\n"
            "}");
  EXPECT_EQ(nlohmann::json::parse(out), value);
  std::string again;
  append_json(again, nlohmann::json::parse(out), 0);
  EXPECT_EQ(again, out);
}

TEST(JsonText, StringsAreEscaped) {
  std::string out;
  append_json(out, nlohmann::json{{"say \"hi\"\n", "tab\there"}}, 0);
  EXPECT_EQ(nlohmann::json::parse(out), (nlohmann::json{{"say \"hi\"\n", "tab\there"}}));
}

}  // namespace
}  // namespace voussoir
