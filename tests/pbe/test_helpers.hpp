#pragma once
// Helpers shared by the pbe tests.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "polyseg/pbe/errors.hpp"

namespace polyseg::pbe::testing {

/// Expects `call` to throw InputError whose message contains every fragment.
template <typename Call>
void expect_input_error(Call call, std::initializer_list<const char*> fragments) {
  try {
    call();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& error) {
    for (const char* fragment : fragments)
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
          << "message '" << error.what() << "' lacks '" << fragment << "'";
  }
}

/// |actual - expected| / |expected| (absolute when expected == 0).
inline double relative_error(double actual, double expected) {
  const double scale = expected != 0.0 ? std::abs(expected) : 1.0;
  return std::abs(actual - expected) / scale;
}

}  // namespace polyseg::pbe::testing
