// mu(I) friction law (thesis Eq. 2.41), its inverse and derivative, the inertial number
// (Eq. 5.28) and the parameter validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "polyseg/rheology/errors.hpp"
#include "polyseg/rheology/mu_i.hpp"

namespace polyseg::rheology {
namespace {

// Thesis Sec. 5.4.1.3.
const MuIParameters kThesis{0.176, 0.643, 0.279};

TEST(Friction, LimitsAndMidpoint) {
  EXPECT_DOUBLE_EQ(friction(0.0, kThesis), kThesis.mu_s);
  EXPECT_DOUBLE_EQ(friction(std::numeric_limits<double>::infinity(), kThesis), kThesis.mu_2);
  // At I = I0 the friction is halfway between mu_s and mu_2.
  EXPECT_DOUBLE_EQ(friction(kThesis.I0, kThesis), 0.5 * (kThesis.mu_s + kThesis.mu_2));
  // Hand evaluation of Eq. 2.41 at I = 0.1: 0.176 + 0.467 / (2.79 + 1).
  EXPECT_NEAR(friction(0.1, kThesis), 0.176 + 0.467 / 3.79, 1e-15);
  EXPECT_DOUBLE_EQ(friction(-1.0, kThesis), kThesis.mu_s);
}

TEST(Friction, MonotoneIncreasing) {
  double previous = friction(0.0, kThesis);
  for (double I = 1e-6; I < 1e6; I *= 1.5) {
    const double mu = friction(I, kThesis);
    EXPECT_GT(mu, previous);
    EXPECT_LT(mu, kThesis.mu_2);
    previous = mu;
  }
}

TEST(Friction, DerivativeMatchesCentralDifference) {
  for (double I : {1e-4, 0.01, 0.279, 1.0, 1.7, 30.0}) {
    const double h = 1e-6 * I;
    const double numerical = (friction(I + h, kThesis) - friction(I - h, kThesis)) / (2 * h);
    EXPECT_NEAR(friction_derivative(I, kThesis), numerical, 1e-7 * std::abs(numerical) + 1e-12)
        << "I = " << I;
  }
  EXPECT_DOUBLE_EQ(friction_derivative(0.0, kThesis), (kThesis.mu_2 - kThesis.mu_s) / kThesis.I0);
  EXPECT_EQ(friction_derivative(std::numeric_limits<double>::infinity(), kThesis), 0.0);
}

TEST(Friction, InverseRoundTrip) {
  for (double I : {1e-8, 1e-3, 0.05, 0.279, 1.0, 1.7057, 100.0, 1e5}) {
    const double back = inertial_number_for_friction(friction(I, kThesis), kThesis);
    // A round-off of a few ulps in mu moves I by ulp(mu) / mu'(I).
    const double tolerance = 8 * std::numeric_limits<double>::epsilon() * kThesis.mu_2 /
                                 friction_derivative(I, kThesis) +
                             1e-13 * I;
    EXPECT_NEAR(back, I, tolerance) << "I = " << I;
  }
  for (double mu = 0.18; mu < 0.64; mu += 0.01)
    EXPECT_NEAR(friction(inertial_number_for_friction(mu, kThesis), kThesis), mu, 1e-14);
}

TEST(Friction, InverseOutsideRangeThrowsWithInclinations) {
  for (double mu : {0.1, 0.176, 0.643, 0.9, std::nan("")}) {
    try {
      (void)inertial_number_for_friction(mu, kThesis);
      FAIL() << "mu = " << mu << " must throw";
    } catch (const NoSteadyFlow& error) {
      const std::string message = error.what();
      // atan(0.176) = 9.98 deg, atan(0.643) = 32.74 deg.
      EXPECT_NE(message.find("9.98 deg < theta < 32.74 deg"), std::string::npos) << message;
      EXPECT_NE(message.find("(mu_s, mu_2)"), std::string::npos) << message;
    }
  }
}

TEST(Friction, InertialNumberOfEq528) {
  // d = 1 mm, gamma_dot = 100 1/s, p = 50 Pa, rho* = 2000: I = 0.1 / sqrt(0.025).
  EXPECT_NEAR(inertial_number(1e-3, 100.0, 50.0, 2000.0), 0.1 / std::sqrt(0.025), 1e-15);
  EXPECT_DOUBLE_EQ(inertial_number(1e-3, -100.0, 50.0, 2000.0),
                   inertial_number(1e-3, 100.0, 50.0, 2000.0));
}

TEST(MuIParameters, ValidationNamesTheKey) {
  auto message_of = [](const MuIParameters& p) -> std::string {
    try {
      p.validate();
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  };
  EXPECT_EQ(message_of(kThesis), "");
  EXPECT_NE(message_of({0.0, 0.6, 0.3}).find("'mu_s'"), std::string::npos);
  EXPECT_NE(message_of({0.5, 0.4, 0.3}).find("'mu_2'"), std::string::npos);
  EXPECT_NE(message_of({0.5, 0.4, 0.3}).find("> mu_s = 0.5"), std::string::npos);
  EXPECT_NE(message_of({0.2, 0.6, 0.0}).find("'I0'"), std::string::npos);
  EXPECT_NE(message_of({0.2, std::nan(""), 0.3}).find("'mu_2'"), std::string::npos);
}

}  // namespace
}  // namespace polyseg::rheology
