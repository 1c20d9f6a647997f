// The sanity figures of issue 3 for the default scene (theta = 30 deg, h = 15 mm,
// nu = 0.63, rho* = 2000 kg/m^3, mu_s = 0.176, mu_2 = 0.643, I0 = 0.279, d = 1.25 mm),
// recomputed here from first principles (Eq. 2.41 inverted by hand, the lithostatic pressure
// and the Bagnold integral) and then compared with the quoted numbers at the
// precision they were quoted.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "polyseg/rheology/flow_regime.hpp"
#include "polyseg/rheology/fully_developed.hpp"

namespace polyseg::rheology {
namespace {

constexpr double kPi = std::numbers::pi;
const MuIParameters kThesis{0.176, 0.643, 0.279};
const ChuteColumn kScene{150, 0.015, 30.0 * kPi / 180.0, 2000.0, 0.63, 9.81};
constexpr double kDiameter = 1.25e-3;

// mu_s + (mu_2 - mu_s) I / (I0 + I) = t  <=>  I = I0 (t - mu_s) / (mu_2 - t).
double hand_inertial_number(double tan_theta) {
  return 0.279 * (tan_theta - 0.176) / (0.643 - tan_theta);
}

TEST(SanityFigures, InertialNumberAt30Degrees) {
  const double expected = hand_inertial_number(std::tan(kPi / 6));
  EXPECT_NEAR(inertial_number_for_friction(std::tan(kPi / 6), kThesis), expected, 1e-14);
  EXPECT_NEAR(expected, 1.71, 0.005);  // issue: "I ~ 1.71"
}

TEST(SanityFigures, SteadyInclinationRange) {
  const double lower = std::atan(0.176) * 180 / kPi;
  const double upper = std::atan(0.643) * 180 / kPi;
  EXPECT_NEAR(lower, 9.98, 0.005);  // issue: "9.98 deg < theta < 32.74 deg"
  EXPECT_NEAR(upper, 32.74, 0.005);
  EXPECT_EQ(classify_flow_regime((lower - 0.01) * kPi / 180, kThesis).regime, FlowRegime::arrests);
  EXPECT_EQ(classify_flow_regime((lower + 0.01) * kPi / 180, kThesis).regime, FlowRegime::steady);
  EXPECT_EQ(classify_flow_regime((upper - 0.01) * kPi / 180, kThesis).regime, FlowRegime::steady);
  EXPECT_EQ(classify_flow_regime((upper + 0.01) * kPi / 180, kThesis).regime,
            FlowRegime::accelerates);
}

TEST(SanityFigures, BagnoldSurfaceVelocityAndBaseShearRate) {
  const double I = hand_inertial_number(std::tan(kPi / 6));
  const double root = std::sqrt(0.63 * 9.81 * std::cos(kPi / 6));  // sqrt(p / rho* / (h-z))
  const double surface_velocity = 2.0 / 3.0 * I / kDiameter * root * std::pow(0.015, 1.5);
  const double base_shear_rate = I / kDiameter * root * std::sqrt(0.015);
  EXPECT_NEAR(bagnold_velocity(kScene, kThesis, kDiameter, 0.015), surface_velocity,
              1e-13 * surface_velocity);
  EXPECT_NEAR(bagnold_shear_rate(kScene, kThesis, kDiameter, 0.0), base_shear_rate,
              1e-13 * base_shear_rate);
  // Issue: "about 3.9 m/s" (we get 3.866) and "about 385 1/s" (we get 386.6 for d = 1.25 mm;
  // 385.6 for d = M1 = 1.2535 mm of Table 5.1): both agree to the quoted precision of ~0.5 %.
  EXPECT_NEAR(surface_velocity, 3.9, 0.05);
  EXPECT_NEAR(base_shear_rate, 385.0, 0.005 * 385.0);
  EXPECT_NEAR(base_shear_rate, 386.634, 0.001);
  EXPECT_NEAR(I / 1.2535e-3 * root * std::sqrt(0.015), 385.555, 0.001);
}

}  // namespace
}  // namespace polyseg::rheology
