#pragma once
// Errors in user input, carrying what a user needs to fix it: the file, the
// element at fault, and the fix. Every core function that validates input
// throws these; the CLI prints them and exits with a non-zero code.

#include <stdexcept>
#include <string>

namespace voussoir {

class InputError : public std::runtime_error {
 public:
  // source:  the file (or other origin) of the input, e.g. "vault.json"
  // element: the element at fault, e.g. "edges[12]" or "line 4, column 7"
  // problem: what is wrong; fix: what the user should do about it
  InputError(std::string source, std::string element, std::string problem, std::string fix)
      : std::runtime_error(compose(source, element, problem, fix)),
        source_(std::move(source)),
        element_(std::move(element)),
        problem_(std::move(problem)),
        fix_(std::move(fix)) {}

  const std::string& source() const { return source_; }
  const std::string& element() const { return element_; }
  const std::string& problem() const { return problem_; }
  const std::string& fix() const { return fix_; }
  // The same error said of another source (a core function's error, told
  // about the user's file by the command that read it).
  InputError in(std::string other_source) const { return InputError(std::move(other_source), element_, problem_, fix_); }

 private:
  static std::string compose(const std::string& source, const std::string& element,
                             const std::string& problem, const std::string& fix) {
    std::string message = source;
    if (!element.empty()) message += ": " + element;
    message += ": " + problem;
    if (!fix.empty()) message += " (fix: " + fix + ")";
    return message;
  }

  std::string source_;
  std::string element_;
  std::string problem_;
  std::string fix_;
};

// A numerical method that did not reach its goal (no convergence, a singular
// system, an infeasible constraint set). Reported, never hidden.
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// At most `limit` bytes of `text`, every byte outside printable ASCII as
// '?': a word of a file quoted in a message.
inline std::string printable_excerpt(const std::string& text, size_t limit = 40) {
  std::string shown = text.substr(0, limit);
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  return shown;
}

}  // namespace voussoir
