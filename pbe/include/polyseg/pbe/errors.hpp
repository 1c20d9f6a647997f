#pragma once
// Errors of the pbe core.
//
// Bad arguments from a caller (NaN, negative sizes, too few moments, ...) throw InputError,
// whose message names the argument, what was wrong and what is allowed. Numerical outcomes
// of valid input (non-realizable moments, singular DQMOM systems) are never exceptions: they
// are returned as a status in the result object, so a per-cell loop can keep going.
#include <stdexcept>
#include <string>

namespace polyseg::pbe {

class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace polyseg::pbe
