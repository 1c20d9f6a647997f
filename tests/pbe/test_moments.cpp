// Moments from size classes, particle samples and normalisation (thesis Eq. 5.19).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "polyseg/pbe/moments.hpp"
#include "test_helpers.hpp"

namespace {

using namespace polyseg::pbe;

using polyseg::pbe::testing::expect_input_error;

TEST(MomentsFromClasses, WeightsEachClassByItsVolumeFraction) {
  const std::vector<double> d = {0.5, 1.0, 2.0};
  const std::vector<double> fraction = {0.2, 0.5, 0.3};
  const auto m = moments_from_classes(d, fraction, 4);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_DOUBLE_EQ(m[0], 1.0);
  EXPECT_DOUBLE_EQ(m[1], 0.2 * 0.5 + 0.5 * 1.0 + 0.3 * 2.0);
  EXPECT_DOUBLE_EQ(m[2], 0.2 * 0.25 + 0.5 * 1.0 + 0.3 * 4.0);
  EXPECT_DOUBLE_EQ(m[3], 0.2 * 0.125 + 0.5 * 1.0 + 0.3 * 8.0);
}

TEST(MomentsFromClasses, NormalisesFractionsThatDoNotSumToOne) {
  const std::vector<double> d = {1.0, 3.0};
  const auto scaled = moments_from_classes(d, std::vector<double>{2.0, 6.0}, 3);
  const auto unit = moments_from_classes(d, std::vector<double>{0.25, 0.75}, 3);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(scaled[k], unit[k]);
  EXPECT_DOUBLE_EQ(unit[1], 2.5);
}

TEST(MomentsFromClasses, RejectsBadInputNamingItAndTheAllowedRange) {
  const std::vector<double> ok = {1.0, 2.0};
  const std::vector<double> fractions = {0.5, 0.5};
  expect_input_error(
      [&] {
        moments_from_classes(std::vector<double>{2.0, 1.0}, fractions, 2);
      },
      {"diameters[1]", "strictly increasing"});
  expect_input_error(
      [&] {
        moments_from_classes(std::vector<double>{1.0, 1.0}, fractions, 2);
      },
      {"diameters[1]", "strictly increasing"});
  expect_input_error(
      [&] {
        moments_from_classes(std::vector<double>{-1.0, 2.0}, fractions, 2);
      },
      {"diameters[0]", "not positive", "> 0"});
  expect_input_error(
      [&] {
        moments_from_classes(std::vector<double>{1.0, std::nan("")}, fractions, 2);
      },
      {"diameters[1]", "not finite"});
  expect_input_error(
      [&] {
        moments_from_classes(ok, std::vector<double>{0.5, -0.1}, 2);
      },
      {"volume_fractions[1]", "negative", ">= 0"});
  expect_input_error(
      [&] {
        moments_from_classes(ok, std::vector<double>{0.0, 0.0}, 2);
      },
      {"all zero"});
  expect_input_error([&] { moments_from_classes(ok, std::vector<double>{1.0}, 2); },
                     {"volume_fractions", "1 entries", "2"});
  expect_input_error([&] { moments_from_classes(ok, fractions, 0); }, {"count = 0", ">= 1"});
  expect_input_error([&] { moments_from_classes({}, {}, 2); }, {"empty"});
}

TEST(MomentsFromSamples, WeightsEachParticleByItsVolume) {
  // Particles of diameters 1 and 2: volumes 1 and 8, so M_1 = (1 + 16) / 9.
  const std::vector<double> d = {2.0, 1.0};
  const auto m = moments_from_samples(d, {}, 3);
  EXPECT_DOUBLE_EQ(m[0], 1.0);
  EXPECT_DOUBLE_EQ(m[1], 17.0 / 9.0);
  EXPECT_DOUBLE_EQ(m[2], (1.0 + 8.0 * 4.0) / 9.0);
}

TEST(MomentsFromSamples, MultiplicitiesEqualRepeatedParticles) {
  const auto weighted =
      moments_from_samples(std::vector<double>{1.0, 2.0}, std::vector<double>{3.0, 1.0}, 4);
  const auto repeated = moments_from_samples(std::vector<double>{1.0, 1.0, 2.0, 1.0}, {}, 4);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(weighted[k], repeated[k], 1e-15 * repeated[k]);
}

TEST(MomentsFromSamples, RejectsBadInput) {
  expect_input_error(
      [] {
        moments_from_samples(std::vector<double>{1.0, 0.0}, {}, 2);
      },
      {"diameters[1]", "not positive"});
  expect_input_error(
      [] { moments_from_samples(std::vector<double>{1.0}, std::vector<double>{-1.0}, 2); },
      {"weights[0]", "negative"});
  expect_input_error(
      [] {
        moments_from_samples(std::vector<double>{1.0, 2.0}, std::vector<double>{1.0}, 2);
      },
      {"weights", "1 entries"});
  expect_input_error(
      [] { moments_from_samples(std::vector<double>{1.0}, std::vector<double>{0.0}, 2); },
      {"all zero"});
  expect_input_error([] { moments_from_samples(std::vector<double>{1e200}, {}, 2); },
                     {"overflows"});
}

TEST(NormalizeMoments, DividesByTheZerothMoment) {
  const auto m = normalize_moments(std::vector<double>{4.0, 2.0, 8.0});
  EXPECT_EQ(m, (std::vector<double>{1.0, 0.5, 2.0}));
}

TEST(NormalizeMoments, RejectsNonPositiveMassAndNonFiniteMoments) {
  expect_input_error(
      [] {
        normalize_moments(std::vector<double>{0.0, 1.0});
      },
      {"M_0 = 0", "M_0 > 0"});
  expect_input_error(
      [] {
        normalize_moments(std::vector<double>{-1.0, 1.0});
      },
      {"M_0 = -1", "not positive"});
  expect_input_error(
      [] {
        normalize_moments(std::vector<double>{1.0, std::numeric_limits<double>::infinity()});
      },
      {"moments[1]", "not finite"});
  expect_input_error([] { normalize_moments({}); }, {"no moments"});
}

}  // namespace
