// Bidisperse steady balance of segregation and diffusion (class mode, constant shear rate
// and D) against its exact profile.
//
// Derivation. Two classes, sizes xi_1 < xi_2, Delta = xi_2 - xi_1, phi_1 + phi_2 = 1, mean
// d = phi_1 xi_1 + phi_2 xi_2 = xi_2 - phi_1 Delta. Marks: v_a = q (xi_a/d - 1) with
// q = gamma_dot g cos(theta)/c, so v_1 = q (xi_1 - d)/d = -q phi_2 Delta / d. With no flux
// through base and surface the steady flux of class 1 vanishes everywhere:
//   phi_1 v_1 - D dphi_1/dz = 0  =>  dphi/dz = -(q Delta / D) phi (1 - phi) / (xi_2 - phi Delta).
// Partial fractions, (xi_2 - phi Delta)/(phi (1 - phi)) = xi_2/phi + xi_1/(1 - phi), give the
// implicit logistic-type profile
//   xi_2 ln(phi) - xi_1 ln(1 - phi) = -(q Delta / D) z + C,
// whose left side increases monotonically in phi (so phi(z) is unique), with C fixed by the
// conserved amount: int_0^H phi dz = phi_mean H. Small particles gather at the base.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"

namespace polyseg::transport {
namespace {

constexpr double kSmall = 1.0, kLarge = 2.0, kH = 1.0, kD = 1.0, kQ = 8.0, kMean = 0.5;

/// phi(z) for the constant C: solves xi_2 ln(phi) - xi_1 ln(1-phi) = C - (q Delta/D) z.
double exact_phi(double z, double constant) {
  const double target = constant - kQ * (kLarge - kSmall) / kD * z;
  double lo = 1e-300, hi = 1.0 - 1e-16;
  for (int i = 0; i < 200; ++i) {  // bisection in the monotone left side
    const double mid = 0.5 * (lo + hi);
    const double value = kLarge * std::log(mid) - kSmall * std::log1p(-mid);
    (value < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Mean of phi over [a, b] by 8-point Gauss-Legendre on 4 sub-intervals.
double mean_over(double a, double b, double constant) {
  static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                              -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                              0.7966664774136267,  0.9602898564975363};
  static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                              0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                              0.2223810344533745, 0.1012285362903763};
  double sum = 0.0;
  const int parts = 4;
  const double h = (b - a) / parts;
  for (int p = 0; p < parts; ++p)
    for (int i = 0; i < 8; ++i)
      sum += 0.5 * w[i] * exact_phi(a + h * (p + 0.5 + 0.5 * x[i]), constant);
  return sum / parts;
}

double solve_constant() {
  double lo = -50.0, hi = 50.0;  // mean of phi increases with C
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mean_over(0.0, kH, mid) < kMean ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Result {
  double error = 0.0;         // max |phi_1 - exact cell mean|
  double m0_deviation = 0.0;  // local M0 drift of the discrete steady state
};

Result steady_state(const std::string& scheme, int nz, double constant) {
  testing::OperatorSpec spec;
  spec.nz = nz;
  spec.lz = kH;
  spec.scheme = scheme;
  spec.segregation = "marks";
  spec.segregation_parameters = {{"c", 1.0}};
  spec.diffusivity = "constant";
  spec.diffusivity_parameters = {{"D", kD}};
  spec.constants.gravity = 1.0;
  spec.constants.inclination = 0.0;  // q = gamma_dot g cos(theta) / c = gamma_dot
  spec.dqmom_sources = false;
  auto op = testing::make_operator(spec);
  std::vector<double> shear(nz, kQ);
  const FlowFields flow{{}, {}, shear, {}};
  std::vector<double> y(4 * nz);
  for (int j = 0; j < nz; ++j) {
    y[4 * j + 0] = kMean;
    y[4 * j + 1] = 1.0 - kMean;
    y[4 * j + 2] = kMean * kSmall;
    y[4 * j + 3] = (1.0 - kMean) * kLarge;
  }
  // Backward Euler: its fixed point is the discrete steady state whatever the step, and
  // Newton keeps the amount of each class. (Larger steps than 0.01 leave Newton too far from
  // the segregated profile on the first step.)
  integrators::IntegratorSettings settings;
  settings.method = "implicit-euler";
  settings.fixed_step = 0.01;
  settings.relative_tolerance = 1e-9;
  settings.absolute_tolerance = 1e-12;
  testing::integrate(*op, flow, y, 10.0, settings);  // ~10 diffusion times: steady
  std::vector<double> rate(y.size(), 0.0);
  op->add_advection(y, flow, rate);
  op->add_diffusion_and_sources(y, flow, rate);
  double residual = 0.0;
  for (double r : rate) residual = std::max(residual, std::abs(r));
  EXPECT_LT(residual, 1e-9 * nz * nz) << "not steady";  // Newton tolerance times D/dz^2
  Result result;
  for (int j = 0; j < nz; ++j) {
    const double exact = mean_over(j * kH / nz, (j + 1) * kH / nz, constant);
    result.error = std::max(result.error, std::abs(y[4 * j] - exact));
  }
  result.m0_deviation = op->max_local_m0_deviation(y, 1.0);
  return result;
}

TEST(BidisperseSteadyState, ExactProfileSatisfiesTheMassConstraintAndSegregates) {
  const double constant = solve_constant();
  EXPECT_NEAR(mean_over(0.0, kH, constant), kMean, 1e-12);
  EXPECT_GT(exact_phi(0.0, constant), 0.9);  // small particles at the base
  EXPECT_LT(exact_phi(kH, constant), 0.1);   // few at the surface
  // The ODE holds: finite-difference check of dphi/dz at mid depth.
  const double z = 0.5, h = 1e-5;
  const double phi = exact_phi(z, constant);
  const double slope = (exact_phi(z + h, constant) - exact_phi(z - h, constant)) / (2 * h);
  const double d = kLarge - phi * (kLarge - kSmall);
  EXPECT_NEAR(slope, -kQ * (kLarge - kSmall) / kD * phi * (1 - phi) / d, 1e-6);
}

TEST(BidisperseSteadyState, LimitedSchemeConvergesWithSecondOrder) {
  const double constant = solve_constant();
  const Result coarse = steady_state("limited", 20, constant);
  const Result medium = steady_state("limited", 40, constant);
  const Result fine = steady_state("limited", 80, constant);
  const double order1 = std::log2(coarse.error / medium.error);
  const double order2 = std::log2(medium.error / fine.error);
  std::cout << "[ measured ] limited: max errors " << coarse.error << " " << medium.error << " "
            << fine.error << " (orders " << order1 << ", " << order2 << "); local M0 deviation "
            << coarse.m0_deviation << " " << medium.m0_deviation << " " << fine.m0_deviation
            << '\n';
  EXPECT_GT(order2, 1.8);
  EXPECT_LT(order2, 2.3);
  EXPECT_LT(fine.error, 1e-3);
}

TEST(BidisperseSteadyState, UpwindSchemeConvergesWithFirstOrder) {
  const double constant = solve_constant();
  const Result coarse = steady_state("upwind", 20, constant);
  const Result medium = steady_state("upwind", 40, constant);
  const Result fine = steady_state("upwind", 80, constant);
  const double order = std::log2(medium.error / fine.error);
  std::cout << "[ measured ] upwind: max errors " << coarse.error << " " << medium.error << " "
            << fine.error << " (order " << order << "); local M0 deviation " << coarse.m0_deviation
            << " " << medium.m0_deviation << " " << fine.m0_deviation << '\n';
  EXPECT_GT(order, 0.85);
  EXPECT_LT(order, 1.2);
}

}  // namespace
}  // namespace polyseg::transport
