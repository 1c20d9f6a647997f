// Closed-form moments of the volume densities and the distribution parser.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "polyseg/pbe/moments.hpp"
#include "reference_quadrature.hpp"
#include "test_helpers.hpp"

namespace {

using namespace polyseg::pbe;
using polyseg::pbe::testing::expect_input_error;
using polyseg::pbe::testing::relative_error;
namespace ref = polyseg::pbe::reference;

/// \int_lo^hi x^k f(x) dx by composite Simpson with `intervals` (even) panels.
template <typename Density>
double simpson_moment(Density f, int k, double lo, double hi, int intervals = 20000) {
  const double h = (hi - lo) / intervals;
  double sum = 0.0;
  for (int i = 0; i <= intervals; ++i) {
    const double x = lo + i * h;
    const double w = (i == 0 || i == intervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += w * std::pow(x, k) * f(x);
  }
  return sum * h / 3.0;
}

TEST(DistributionMoments, NormalMatchesTheTextbookPolynomials) {
  const double mu = 1.5, s = 0.4;
  const auto m = distribution_moments({Distribution::Kind::normal, mu, s}, 5);
  EXPECT_DOUBLE_EQ(m[1], mu);
  EXPECT_NEAR(m[2], mu * mu + s * s, 1e-15);
  EXPECT_NEAR(m[3], mu * mu * mu + 3 * mu * s * s, 1e-14);
  EXPECT_NEAR(m[4], std::pow(mu, 4) + 6 * mu * mu * s * s + 3 * std::pow(s, 4), 1e-14);
}

TEST(DistributionMoments, LognormalMatchesNumericalIntegration) {
  const double mu = 0.2, sigma = 0.3;
  const auto m = distribution_moments({Distribution::Kind::lognormal, mu, sigma}, 5);
  // Integrate in t = ln x: x^k f(x) dx = exp(k t) N(t; mu, sigma) dt.
  const auto density = [&](double t) {
    return std::exp(-0.5 * std::pow((t - mu) / sigma, 2)) / (sigma * std::sqrt(2 * M_PI));
  };
  for (int k = 0; k < 5; ++k) {
    const auto integrand = [&](double t) { return std::exp(k * t) * density(t); };
    EXPECT_LT(relative_error(m[k], simpson_moment(integrand, 0, mu - 12 * sigma, mu + 12 * sigma)),
              1e-12)
        << "k = " << k;
  }
}

TEST(DistributionMoments, GammaWithShapeOneHasFactorialMoments) {
  const auto m = distribution_moments({Distribution::Kind::gamma, 1.0, 2.0}, 8);
  double factorial = 1.0;
  for (int k = 0; k < 8; ++k) {
    EXPECT_DOUBLE_EQ(m[k], factorial * std::pow(2.0, k));
    factorial *= k + 1;
  }
}

TEST(DistributionMoments, UniformMatchesThePowerDifferenceFormula) {
  const double a = 0.5, b = 2.0;
  const auto m = distribution_moments({Distribution::Kind::uniform, a, b}, 8);
  for (int k = 0; k < 8; ++k)
    EXPECT_LT(relative_error(m[k], (std::pow(b, k + 1) - std::pow(a, k + 1)) / ((k + 1) * (b - a))),
              1e-15);
}

TEST(DistributionMoments, BetaMatchesTheJacobiQuadratureFromItsRecurrence) {
  // Independent: the 8-node Gauss quadrature of the Jacobi recurrence integrates x^k exactly.
  const auto quadrature = ref::gauss(ref::beta_recurrence(2, 5, 8));
  const auto exact = ref::moments_of(quadrature, 12);
  const auto m = distribution_moments({Distribution::Kind::beta, 2.0, 5.0}, 12);
  for (int k = 0; k < 12; ++k) EXPECT_LT(relative_error(m[k], exact[k]), 1e-13) << "k = " << k;
}

TEST(DistributionMoments, BetaOnAnIntervalMatchesNumericalIntegration) {
  const Distribution d{Distribution::Kind::beta, 2.0, 3.0, 0.5, 2.0};
  const auto m = distribution_moments(d, 6);
  const auto density = [](double x) {
    const double t = (x - 0.5) / 1.5;
    return 12.0 * t * (1 - t) * (1 - t) / 1.5;  // 1 / B(2, 3) = 12
  };
  for (int k = 0; k < 6; ++k)
    EXPECT_LT(relative_error(m[k], simpson_moment(density, k, 0.5, 2.0)), 1e-12) << "k = " << k;
}

TEST(DistributionMoments, RejectsParametersOutsideTheirRange) {
  expect_input_error(
      [] {
        distribution_moments({Distribution::Kind::normal, 1.0, 0.0}, 3);
      },
      {"normal", "sd = 0", "> 0"});
  expect_input_error(
      [] {
        distribution_moments({Distribution::Kind::uniform, 2.0, 1.0}, 3);
      },
      {"uniform", "b = 1", "b > a"});
  expect_input_error(
      [] {
        distribution_moments({Distribution::Kind::gamma, -1.0, 1.0}, 3);
      },
      {"gamma", "shape = -1"});
  expect_input_error(
      [] {
        distribution_moments({Distribution::Kind::beta, 2.0, 5.0, 1.0, 1.0}, 3);
      },
      {"beta", "upper = 1", "upper > lower"});
  expect_input_error(
      [] {
        distribution_moments({Distribution::Kind::lognormal, 0.0, 1.0}, 0);
      },
      {"count = 0"});
  expect_input_error(
      [] {
        distribution_moments({Distribution::Kind::lognormal, 100.0, 10.0}, 30);
      },
      {"overflows"});
}

TEST(ParseDistribution, ReadsEachForm) {
  const auto lognormal = parse_distribution("lognormal:0.2,0.3");
  EXPECT_EQ(lognormal.kind, Distribution::Kind::lognormal);
  EXPECT_DOUBLE_EQ(lognormal.p1, 0.2);
  EXPECT_DOUBLE_EQ(lognormal.p2, 0.3);
  const auto beta = parse_distribution("beta:2,5,0.5,2");
  EXPECT_EQ(beta.kind, Distribution::Kind::beta);
  EXPECT_DOUBLE_EQ(beta.lower, 0.5);
  EXPECT_DOUBLE_EQ(beta.upper, 2.0);
  const auto unit_beta = parse_distribution("beta:2,5");
  EXPECT_DOUBLE_EQ(unit_beta.lower, 0.0);
  EXPECT_DOUBLE_EQ(unit_beta.upper, 1.0);
  EXPECT_EQ(parse_distribution("normal:1,0.1").kind, Distribution::Kind::normal);
  EXPECT_EQ(parse_distribution("gamma:4,0.25").kind, Distribution::Kind::gamma);
  EXPECT_EQ(parse_distribution("uniform:0.5,2").kind, Distribution::Kind::uniform);
}

TEST(ParseDistribution, RejectsMalformedTextListingTheAcceptedForms) {
  expect_input_error([] { parse_distribution("weibull:1,2"); },
                     {"unknown distribution 'weibull'", "lognormal:mu,sigma", "beta:alpha,beta"});
  expect_input_error([] { parse_distribution("normal"); }, {"no ':'", "accepted"});
  expect_input_error([] { parse_distribution("normal:1,x"); }, {"'x'", "not a number"});
  expect_input_error([] { parse_distribution("normal:1,2,3"); }, {"3 parameters"});
  expect_input_error([] { parse_distribution("normal:1,-2"); }, {"sd = -2"});
}

}  // namespace
