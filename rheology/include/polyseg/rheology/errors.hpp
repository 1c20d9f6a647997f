#pragma once
// Errors of the rheology library.
//
// InputError: a parameter outside its allowed range (the message names the key, the value and
// the allowed range). NoSteadyFlow: valid parameters for which the fully developed chute flow
// of mode (a) does not exist (tan(theta) outside (mu_s, mu_2)); the message gives the
// admissible inclination range in degrees. Numerical outcomes inside per-cell loops are never
// exceptions: they are returned as a ColumnStatus (status.hpp).
#include <stdexcept>

namespace polyseg::rheology {

class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class NoSteadyFlow : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

}  // namespace polyseg::rheology
