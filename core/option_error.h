#pragma once
// Bad options of a command or a core function (a friction <= 0, a load on a
// support), a kind of InputError of its own: a command that says a core
// function's errors again of its input file tells the two apart by type, never
// by the text of their source.

#include <string>
#include <utility>

#include "core/input_error.h"

namespace voussoir {

// Said of "options", never of the input file.
class OptionError : public InputError {
 public:
  // element: the option at fault, e.g. "friction"; problem: what is wrong; fix: what to do
  OptionError(std::string element, std::string problem, std::string fix)
      : InputError("options", std::move(element), std::move(problem), std::move(fix)) {}
};

}  // namespace voussoir
