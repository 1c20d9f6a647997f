#pragma once
// Helpers shared by the argument checks of the pbe core (not installed).
//
// Every check throws InputError with a message naming the function, the argument (with its
// index), what is wrong with it and what is allowed.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <span>
#include <string>

#include "polyseg/pbe/errors.hpp"

namespace polyseg::pbe::detail {

/// Shortest readable form of a double (%.6g), e.g. "1.2535", "-1e-05", "nan".
inline std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

inline std::string indexed(const char* name, std::size_t index) {
  return std::string(name) + "[" + std::to_string(index) + "]";
}

/// Throws unless count >= minimum.
inline void require_count(const char* function, int count, int minimum) {
  if (count < minimum)
    throw InputError(std::string(function) + ": count = " + std::to_string(count) +
                     " moments requested; allowed: count >= " + std::to_string(minimum));
}

/// Throws unless every value is finite.
inline void require_finite(const char* function, const char* name, std::span<const double> values) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw InputError(std::string(function) + ": " + indexed(name, i) + " = " +
                       format_number(values[i]) + " is not finite; allowed: finite numbers");
}

/// Throws unless every value is finite and > 0.
inline void require_positive(const char* function, const char* name,
                             std::span<const double> values) {
  require_finite(function, name, values);
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!(values[i] > 0.0))
      throw InputError(std::string(function) + ": " + indexed(name, i) + " = " +
                       format_number(values[i]) + " is not positive; allowed: values > 0");
}

/// Throws unless every value is finite and >= 0.
inline void require_non_negative(const char* function, const char* name,
                                 std::span<const double> values) {
  require_finite(function, name, values);
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i] < 0.0)
      throw InputError(std::string(function) + ": " + indexed(name, i) + " = " +
                       format_number(values[i]) + " is negative; allowed: values >= 0");
}

}  // namespace polyseg::pbe::detail
