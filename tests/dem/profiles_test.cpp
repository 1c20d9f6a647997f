#include "polyseg/dem/profiles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "lattice.hpp"
#include "polyseg/dem/errors.hpp"
#include "polyseg/dem/steady.hpp"

namespace polyseg::dem {
namespace {

TEST(ShearRate, ExactForALinearProfileIncludingTheEnds) {
  const double dz = 0.5e-3, rate = 40.0;
  std::vector<double> u;
  for (int k = 0; k < 6; ++k) u.push_back(rate * (k + 0.5) * dz);
  std::vector<unsigned char> solid(6, 1);
  for (double g : shear_rate_profile(u, solid, dz)) EXPECT_NEAR(g, rate, 1e-9);
  solid[5] = 0;  // no solid in the top bin: one-sided below it, zero in it
  const auto cut = shear_rate_profile(u, solid, dz);
  EXPECT_NEAR(cut[4], rate, 1e-9);
  EXPECT_EQ(cut[5], 0.0);
}

TEST(ProfileAccumulator, VolumeWeightedAverageOverFramesAboveTheBase) {
  const double d = 1e-3, base = 2e-3;
  // Layer k moves at 0.1 (k + 1) m/s in frame one and 0.3 (k + 1) in frame two: mean 0.2 (k+1).
  ParticleFrame one, two;
  testing::add_lattice(one, 3, 2, 5, d, base, 2, [](int k) { return 0.1 * (k + 1); });
  testing::add_lattice(two, 3, 2, 5, d, base, 2, [](int k) { return 0.3 * (k + 1); });
  ProfileAccumulator accumulator(6 * d, d, 6 * d * d);
  accumulator.add(one, {}, base);
  accumulator.add(two, {}, base);
  const FlowProfile profile = accumulator.result();
  EXPECT_EQ(profile.frames, 2u);
  ASSERT_EQ(profile.height.size(), 6u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(profile.height[k], (k + 0.5) * d, 1e-15);
    EXPECT_NEAR(profile.velocity[k], 0.2 * (k + 1), 1e-12);
    EXPECT_NEAR(profile.solid_fraction[k], std::numbers::pi / 6.0, 1e-12);
    EXPECT_NEAR(profile.shear_rate[k], 0.2 / d, 1e-9);
  }
  EXPECT_EQ(profile.solid_fraction[5], 0.0);
  EXPECT_EQ(profile.shear_rate[5], 0.0);
  EXPECT_THROW(ProfileAccumulator(0.0, d, 1.0), SettingsError);
}

TEST(ProfileAccumulator, BaseParticlesAreSkipped) {
  const double d = 1e-3;
  ParticleFrame frame;
  testing::add_lattice(frame, 2, 2, 1, d, 0.0, 1, [](int) { return 5.0; });
  testing::add_lattice(frame, 2, 2, 1, d, d, 2, [](int) { return 1.0; });
  std::vector<unsigned char> is_base(frame.size(), 0);
  for (int i = 0; i < 4; ++i) is_base[i] = 1;
  ProfileAccumulator accumulator(2 * d, d, 4 * d * d);
  accumulator.add(frame, is_base, d);
  const auto profile = accumulator.result();
  EXPECT_NEAR(profile.velocity[0], 1.0, 1e-12);
  EXPECT_EQ(profile.solid_fraction[1], 0.0);
}

TEST(SteadyState, RampThenPlateau) {
  std::vector<double> t, ramp_plateau, ramp;
  for (int k = 0; k <= 50; ++k) {
    t.push_back(0.1 * k);
    ramp_plateau.push_back(std::min(t.back(), 2.0));
    ramp.push_back(t.back());
  }
  EXPECT_NEAR(trend_slope(t, ramp), 1.0, 1e-12);
  const auto steady = steady_state_time(t, ramp_plateau, 0.02, 1.0);
  ASSERT_TRUE(steady.has_value());
  EXPECT_GE(*steady, 1.7);
  EXPECT_LE(*steady, 2.0 + 1e-12);
  EXPECT_FALSE(steady_state_time(t, ramp, 0.02, 1.0).has_value());
  // A plateau shorter than min_duration is not steady.
  EXPECT_FALSE(steady_state_time(t, ramp_plateau, 0.02, 3.5).has_value());
}

TEST(SteadyState, FluctuationsAroundAConstantAreSteady) {
  std::vector<double> t, v;
  for (int k = 0; k <= 60; ++k) {
    t.push_back(0.1 * k);
    v.push_back(1.0 + (k % 2 == 0 ? 0.01 : -0.01));
  }
  const auto steady = steady_state_time(t, v, 0.01, 1.0);
  ASSERT_TRUE(steady.has_value());
  EXPECT_NEAR(*steady, 0.0, 1e-12);
}

}  // namespace
}  // namespace polyseg::dem

namespace polyseg::dem {
namespace {

TEST(RheologyProfile, PressureFromTheWeightAboveAndInertialNumber) {
  const double d = 1e-3, rho = 2000.0, g = 9.81, theta = std::numbers::pi / 6.0;
  const double phi = std::numbers::pi / 6.0;
  ParticleFrame frame;
  testing::add_lattice(frame, 3, 2, 5, d, 0.0, 2, [](int k) { return 0.2 * (k + 1); });
  ProfileAccumulator accumulator(6 * d, d, 6 * d * d);
  accumulator.add(frame, {}, 0.0);
  const FlowProfile profile = accumulator.result();
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(profile.mean_diameter[k], d, 1e-15);
  EXPECT_EQ(profile.mean_diameter[5], 0.0);
  const RheologyProfile rheology = rheology_profile(profile, theta, rho, g);
  for (int k = 0; k < 5; ++k) {
    const double p = rho * g * std::cos(theta) * phi * d * (4 - k + 0.5);
    EXPECT_NEAR(rheology.pressure[k], p, 1e-9 * p) << k;
    EXPECT_NEAR(rheology.inertial_number[k], 200.0 * d / std::sqrt(p / rho), 1e-7) << k;
  }
  EXPECT_EQ(rheology.pressure[5], 0.0);
  EXPECT_EQ(rheology.inertial_number[5], 0.0);
  EXPECT_THROW(rheology_profile(profile, theta, 0.0, g), SettingsError);
}

}  // namespace
}  // namespace polyseg::dem
