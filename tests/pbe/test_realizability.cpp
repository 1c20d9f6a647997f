// Realizability of moment sequences on the real line, the half line and an interval.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "polyseg/pbe/quadrature.hpp"
#include "polyseg/pbe/realizability.hpp"
#include "reference_quadrature.hpp"
#include "test_helpers.hpp"

namespace {

using namespace polyseg::pbe;
using polyseg::pbe::testing::expect_input_error;
namespace ref = polyseg::pbe::reference;

std::vector<double> moments_of(const std::vector<double>& weights, const std::vector<double>& nodes,
                               int count) {
  std::vector<double> m(count);
  moments_from_quadrature(weights, nodes, m);
  return m;
}

bool contains(const std::string& text, const char* fragment) {
  return text.find(fragment) != std::string::npos;
}

TEST(Realizability, MomentsOfDensitiesAreInterior) {
  for (int count : {1, 2, 3, 4, 7, 12}) {
    const auto uniform = ref::beta_moments(1, 1, count);
    for (Support support : {Support::real_line(), Support::half_line(), Support::interval(0, 1)}) {
      const auto report = check_realizability(uniform, support);
      EXPECT_EQ(report.status, Realizability::interior) << count << ": " << report.condition;
      EXPECT_EQ(report.support_points, count / 2);
      EXPECT_EQ(report.failing_index, -1);
    }
    EXPECT_EQ(check_realizability(ref::normal_moments(0, 1, count), Support::real_line()).status,
              Realizability::interior);
    EXPECT_EQ(check_realizability(ref::gamma_moments(1, 1, count)).status, Realizability::interior);
  }
}

TEST(Realizability, MonodispersePsdIsOnTheBoundaryWithOnePoint) {
  const auto m = moments_of({1.0}, {1.3}, 4);
  const auto report = check_realizability(m);
  EXPECT_EQ(report.status, Realizability::boundary) << report.condition;
  EXPECT_EQ(report.support_points, 1);
  EXPECT_EQ(report.failing_index, 2);
  EXPECT_TRUE(contains(report.condition, "zeta_2")) << report.condition;
  EXPECT_TRUE(contains(report.condition, "1-point measure")) << report.condition;
  EXPECT_EQ(check_realizability(m, Support::real_line()).status, Realizability::boundary);
}

TEST(Realizability, TwoSizesAskedForSixMomentsAreOnTheBoundary) {
  const auto m = moments_of({0.3, 0.7}, {0.8, 1.6}, 6);
  for (Support support : {Support::real_line(), Support::half_line(), Support::interval(0, 2)}) {
    const auto report = check_realizability(m, support);
    EXPECT_EQ(report.status, Realizability::boundary) << report.condition;
    EXPECT_EQ(report.support_points, 2);
    EXPECT_EQ(report.failing_index, 4);
  }
}

TEST(Realizability, AtomAtTheLowerEndOfTheHalfLineIsABoundary) {
  // 0.5 delta(0) + 0.5 delta(1): zeta_3 = 0 on [0, inf).
  const auto m = moments_of({0.5, 0.5}, {0.0, 1.0}, 4);
  const auto report = check_realizability(m, Support::half_line());
  EXPECT_EQ(report.status, Realizability::boundary) << report.condition;
  EXPECT_EQ(report.failing_index, 3);
  EXPECT_TRUE(contains(report.condition, "zeta_3")) << report.condition;
  EXPECT_EQ(check_realizability(m, Support::real_line()).status, Realizability::interior);
}

TEST(Realizability, MassAtBothEndsOfAnIntervalIsABoundary) {
  // p_2 = 1: the variance is the largest an interval allows for the mean.
  const auto m = moments_of({0.5, 0.5}, {0.0, 1.0}, 4);
  const auto report = check_realizability(m, Support::interval(0, 1));
  EXPECT_EQ(report.status, Realizability::boundary) << report.condition;
  EXPECT_EQ(report.failing_index, 2);
  EXPECT_TRUE(contains(report.condition, "p_2")) << report.condition;
  EXPECT_EQ(check_realizability(m, Support::interval(-1, 2)).status, Realizability::interior);
}

TEST(Realizability, NegativeVarianceNamesB1) {
  const std::vector<double> m = {1.0, 1.0, 0.5};
  const auto report = check_realizability(m, Support::real_line());
  EXPECT_EQ(report.status, Realizability::not_realizable);
  EXPECT_EQ(report.failing_index, 2);
  EXPECT_TRUE(contains(report.condition, "b_1 = -5.000e-01 is not positive")) << report.condition;
}

TEST(Realizability, NegativeMassBelowZeroNamesZeta3) {
  // 0.5 delta(-1) + 0.5 delta(3): positive mean and variance, but mass below zero.
  const auto m = moments_of({0.5, 0.5}, {-1.0, 3.0}, 4);
  EXPECT_EQ(check_realizability(m, Support::real_line()).status, Realizability::interior);
  const auto report = check_realizability(m, Support::half_line());
  EXPECT_EQ(report.status, Realizability::not_realizable);
  EXPECT_EQ(report.failing_index, 3);
  // zeta_1 = mean = 1, zeta_2 = variance / mean = 4, zeta_3 = a_1 - zeta_2 = 1 - 4.
  EXPECT_TRUE(contains(report.condition, "zeta_3 = -3.000e+00 is not positive"))
      << report.condition;
  EXPECT_EQ(report.support_points, 1);
}

TEST(Realizability, NegativeMeanFailsZeta1) {
  const std::vector<double> m = {1.0, -0.5, 1.0};
  const auto report = check_realizability(m, Support::half_line());
  EXPECT_EQ(report.status, Realizability::not_realizable);
  EXPECT_EQ(report.failing_index, 1);
  EXPECT_TRUE(contains(report.condition, "zeta_1")) << report.condition;
}

TEST(Realizability, DensityWiderThanTheIntervalFailsACanonicalMoment) {
  // U(0, 1) on [0, 0.6]: with mean 0.5 the variance can be at most 0.5 * 0.1 < 1/12.
  const auto uniform = ref::beta_moments(1, 1, 6);
  const auto report = check_realizability(uniform, Support::interval(0.0, 0.6));
  EXPECT_EQ(report.status, Realizability::not_realizable);
  EXPECT_EQ(report.failing_index, 2);
  EXPECT_TRUE(contains(report.condition, "p_2 = ")) << report.condition;
  EXPECT_TRUE(contains(report.condition, "is not in (0, 1)")) << report.condition;
  // On [0, 0.9] the six moments are realizable: the 3-node Gauss quadrature of U(0, 1) lies
  // inside (nodes 0.11, 0.5, 0.89).
  EXPECT_EQ(check_realizability(uniform, Support::interval(0.0, 0.9)).status,
            Realizability::interior);
}

TEST(Realizability, MomentsInconsistentWithAPointMassAreNotRealizable) {
  const std::vector<double> m = {1.0, 1.0, 1.0, 2.0};
  const auto report = check_realizability(m, Support::real_line());
  EXPECT_EQ(report.status, Realizability::not_realizable);
  EXPECT_EQ(report.failing_index, 3);
  EXPECT_TRUE(contains(report.condition, "M_3 = 2 is inconsistent with the 1-point measure"))
      << report.condition;
}

TEST(Realizability, BoundaryMeasureOutsideTheSupportIsNotRealizable) {
  const auto m = moments_of({1.0}, {-0.5}, 3);
  EXPECT_EQ(check_realizability(m, Support::real_line()).status, Realizability::boundary);
  EXPECT_EQ(check_realizability(m, Support::half_line()).status, Realizability::not_realizable);
}

TEST(Realizability, OddCountsCheckTheLastRecurrenceCoefficient) {
  // Five moments: b_2 must be positive too. A 2-point measure has b_2 = 0.
  const auto two_points = moments_of({0.4, 0.6}, {1.0, 2.0}, 5);
  const auto report = check_realizability(two_points, Support::real_line());
  EXPECT_EQ(report.status, Realizability::boundary);
  EXPECT_EQ(report.failing_index, 4);
  auto perturbed = two_points;
  perturbed[4] *= 1 - 1e-6;  // pushes b_2 below zero
  EXPECT_EQ(check_realizability(perturbed, Support::real_line()).status,
            Realizability::not_realizable);
}

TEST(Realizability, NonPositiveMassIsNotRealizable) {
  const auto report = check_realizability(std::vector<double>{0.0, 0.0});
  EXPECT_EQ(report.status, Realizability::not_realizable);
  EXPECT_EQ(report.failing_index, 0);
  EXPECT_TRUE(contains(report.condition, "M_0 = 0 is not positive"));
}

TEST(Realizability, RejectsBadInput) {
  expect_input_error([] { check_realizability({}); }, {"no moments"});
  expect_input_error(
      [] {
        check_realizability(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()});
      },
      {"moments[1]", "not finite"});
  expect_input_error([] { check_realizability(std::vector<double>(40, 1.0)); },
                     {"40 moments", "at most"});
  expect_input_error(
      [] {
        check_realizability(std::vector<double>{1.0, 0.5}, Support::interval(1, 0));
      },
      {"interval [1, 0]", "lower < upper"});
  expect_input_error(
      [] {
        check_realizability(std::vector<double>{1.0, 0.5}, Support::half_line(), -1.0);
      },
      {"boundary_tolerance = -1", "[0, 0.5)"});
}

TEST(Realizability, NamesOfTheStatus) {
  EXPECT_STREQ(to_string(Realizability::interior), "interior");
  EXPECT_STREQ(to_string(Realizability::boundary), "boundary");
  EXPECT_STREQ(to_string(Realizability::not_realizable), "not realizable");
}

}  // namespace
