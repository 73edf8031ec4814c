#pragma once
// CLI11 validators for numeric options: CLI11's own PositiveNumber lets NaN
// through (NaN <= 0 is false), so every floating-point option of voussoir is
// checked to be finite here, and every int option to be a whole number in
// range. A failed check is a usage error (exit code 1) naming the option.

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

namespace voussoir::cli {

inline CLI::Validator finite_number_check(const char* name, bool (*accept)(double), const char* requirement) {
  return CLI::Validator(
      [accept, requirement](std::string& input) -> std::string {
        double value = 0;
        try {
          size_t used = 0;
          value = std::stod(input, &used);
          if (used != input.size()) return "not a number: " + input;
        } catch (const std::exception&) {
          return "not a number: " + input;
        }
        if (!std::isfinite(value) || !accept(value)) return std::string("must be ") + requirement + ", got " + input;
        return std::string();
      },
      requirement, name);
}

inline const CLI::Validator FiniteNumber =
    finite_number_check("FINITE", [](double) { return true; }, "a finite number");
inline const CLI::Validator FinitePositive =
    finite_number_check("POSITIVE", [](double v) { return v > 0; }, "a finite number > 0");
inline const CLI::Validator FiniteNonNegative =
    finite_number_check("NON-NEGATIVE", [](double v) { return v >= 0; }, "a finite number >= 0");

// Whole numbers from lo to hi for int options: CLI11's PositiveNumber names
// its range up to DBL_MAX in the message, and a value beyond int range would
// fail only at conversion ("Could not convert").
inline CLI::Validator whole_number_check(const char* name, long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& input) -> std::string {
        const std::string range = "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
        long long value = 0;
        try {
          size_t used = 0;
          value = std::stoll(input, &used);
          if (used != input.size()) return "must be " + range + ", got " + input;
        } catch (const std::exception&) {
          return "must be " + range + ", got " + input;
        }
        if (value < lo || value > hi) return "must be " + range + ", got " + input;
        return std::string();
      },
      "a whole number from " + std::to_string(lo), name);
}

inline const CLI::Validator WholePositive = whole_number_check("WHOLE > 0", 1, std::numeric_limits<int>::max());
inline const CLI::Validator WholeNonNegative = whole_number_check("WHOLE >= 0", 0, std::numeric_limits<int>::max());

// An input path that exists. Unlike CLI::ExistingFile it lets a folder or a
// device through to the reader (core/input_file.h read_input_file), which
// refuses it as bad input (exit 2) naming the file; a missing path stays a
// usage error (exit 1).
inline const CLI::Validator InputFile(
    [](std::string& path) -> std::string {
      std::error_code error;
      if (!std::filesystem::exists(path, error)) return "File does not exist: " + path;
      return std::string();
    },
    "FILE", "INPUT FILE");

}  // namespace voussoir::cli
