// Mode (b), the finite-volume momentum operator: boundary conditions, state layout, status,
// the analytic Jacobian, and (with the test's own backward Euler) the steady state against
// Bagnold, the regularisation error against its asymptotic estimate, and arrest below mu_s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

#include "implicit_euler.hpp"
#include "polyseg/rheology/errors.hpp"
#include "polyseg/rheology/fully_developed.hpp"
#include "polyseg/rheology/momentum.hpp"

namespace polyseg::rheology {
namespace {

constexpr double kPi = std::numbers::pi;
const MuIParameters kThesis{0.176, 0.643, 0.279};
constexpr double kDiameter = 1.25e-3;

ChuteColumn scene(int nz, double degrees = 30.0) {
  return {nz, 0.015, degrees * kPi / 180.0, 2000.0, 0.63, 9.81};
}

// Eq. 2.41 written out here, independent of the library.
double mu_of(double I) {
  return 0.176 + (0.643 - 0.176) * I / (0.279 + I);
}

// I_theta and C = gamma_dot_Bagnold / sqrt(h - z) * d, by hand.
double hand_I(double tan_theta) {
  return 0.279 * (tan_theta - 0.176) / (0.643 - tan_theta);
}

std::vector<double> bagnold_cells(const ChuteColumn& c, double d) {
  const double t = std::tan(c.inclination);
  const double S = hand_I(t) * std::sqrt(c.solid_fraction * c.gravity * std::cos(c.inclination));
  std::vector<double> u(c.nz);
  for (int j = 0; j < c.nz; ++j) {
    const double w = c.depth - c.cell_centre(j);
    u[j] = 2.0 / 3.0 * S / d * (std::pow(c.depth, 1.5) - std::pow(w, 1.5));
  }
  return u;
}

TEST(MomentumOperator, PlugFlowFeelsOnlyTheBaseNoSlip) {
  const ChuteColumn c = scene(8);
  const double gamma_r = 0.5;
  const MomentumOperator op(c, kThesis, gamma_r);
  const double U = 0.3, dz = c.cell_size();
  std::vector<double> u(c.nz, U), d(c.nz, kDiameter), f(c.nz, 0.0);
  ASSERT_TRUE(op.add_rhs(u, 1, 0, d, f).ok());
  const double g_sin = 9.81 * std::sin(c.inclination);
  // Interior faces have zero shear, hence zero stress.
  for (int j = 1; j < c.nz; ++j) EXPECT_NEAR(f[j], g_sin, 1e-13);
  // Base face: gamma = U / (dz/2) against the no-slip wall.
  const double p0 = 0.63 * 2000 * 9.81 * std::cos(c.inclination) * c.depth;
  const double gamma_b = U / (0.5 * dz);
  const double I_b = kDiameter * gamma_b / std::sqrt(p0 / 2000.0);
  const double tau_b = mu_of(I_b) * p0 * gamma_b / std::sqrt(gamma_b * gamma_b + gamma_r * gamma_r);
  EXPECT_NEAR(f[0], g_sin - tau_b / (0.63 * 2000 * dz), 1e-10 * tau_b / (0.63 * 2000 * dz));
}

TEST(MomentumOperator, StressFreeSurfaceAndMomentumBalance) {
  const ChuteColumn c = scene(12);
  const MomentumOperator op(c, kThesis, 1e-3);
  const double dz = c.cell_size(), rho_bulk = 0.63 * 2000;
  std::vector<double> u(c.nz), d(c.nz), f(c.nz, 0.0);
  for (int j = 0; j < c.nz; ++j) {
    u[j] = 2.0 * std::sin(40.0 * c.cell_centre(j)) + 0.1 * j;  // arbitrary, non-monotone
    d[j] = 1e-3 * (1.0 + 0.3 * std::cos(j));
  }
  ASSERT_TRUE(op.add_rhs(u, 1, 0, d, f).ok());
  // Total momentum: sum_j rho_b dz du_j/dt = rho_b g sin(theta) h - tau_base (nothing leaves
  // through the surface).
  const double p0 = c.pressure_at(0.0);
  const double tau_base = op.shear_stress(u[0] / (0.5 * dz), p0, d[0]);
  const double total = rho_bulk * dz * std::accumulate(f.begin(), f.end(), 0.0);
  EXPECT_NEAR(total, rho_bulk * 9.81 * std::sin(c.inclination) * c.depth - tau_base,
              1e-10 * std::abs(tau_base));
  // Top cell: only the face below acts.
  const int top = c.nz - 1;
  const double gamma = (u[top] - u[top - 1]) / dz;
  const double tau = op.shear_stress(gamma, c.pressure_at(top * dz), 0.5 * (d[top] + d[top - 1]));
  EXPECT_NEAR(f[top], -(0.0 - tau) / (rho_bulk * dz) * -1.0 + 9.81 * std::sin(c.inclination),
              1e-12 * std::abs(tau / (rho_bulk * dz)));
  // And the stress at the surface pressure is zero whatever the shear.
  EXPECT_EQ(op.shear_stress(50.0, 0.0, 1e-3), 0.0);
}

TEST(MomentumOperator, FrictionBoundsTheMomentumChange) {
  // tau_base <= mu_2 p(0) and >= 0 for u >= 0, so the total acceleration lies between
  // g h (sin - mu_2 cos) and g h sin: an accelerating bed above atan(mu_2).
  const ChuteColumn c = scene(20, 40.0);
  const MomentumOperator op(c, kThesis);
  std::vector<double> u = bagnold_cells(scene(20, 25.0), kDiameter), d(20, kDiameter), f(20, 0.0);
  ASSERT_TRUE(op.add_rhs(u, 1, 0, d, f).ok());
  const double mean = std::accumulate(f.begin(), f.end(), 0.0) / c.nz;
  EXPECT_GT(mean, 9.81 * (std::sin(c.inclination) - 0.643 * std::cos(c.inclination)));
  EXPECT_LT(mean, 9.81 * std::sin(c.inclination));
}

TEST(MomentumOperator, InterleavedLayoutAccumulatesIntoItsOwnSlots) {
  const ChuteColumn c = scene(6);
  const MomentumOperator op(c, kThesis, 1e-2);
  const std::size_t stride = 3, offset = 1;
  std::vector<double> u = bagnold_cells(c, kDiameter), d(6, kDiameter);
  std::vector<double> y(stride * 6, 123.0), ydot(stride * 6, 5.0), f(6, 0.0);
  for (int j = 0; j < 6; ++j) y[j * stride + offset] = u[j];
  ASSERT_TRUE(op.add_rhs(u, 1, 0, d, f).ok());
  ASSERT_TRUE(op.add_rhs(y, stride, offset, d, ydot).ok());
  for (int j = 0; j < 6; ++j) {
    EXPECT_DOUBLE_EQ(ydot[j * stride + offset], 5.0 + f[j]);
    EXPECT_EQ(ydot[j * stride], 5.0);
    EXPECT_EQ(ydot[j * stride + 2], 5.0);
  }
  std::vector<double> shear_a(6), shear_b(6);
  ASSERT_TRUE(op.shear_rate_cells(u, 1, 0, shear_a).ok());
  ASSERT_TRUE(op.shear_rate_cells(y, stride, offset, shear_b).ok());
  EXPECT_EQ(shear_a, shear_b);
  EXPECT_THROW((void)op.add_rhs(y, stride, 3, d, ydot), InputError);
  EXPECT_THROW((void)op.add_rhs(std::span<const double>(y).first(15), stride, offset, d,
                                std::span<double>(ydot).first(15)),
               InputError);
}

TEST(MomentumOperator, BadStateIsAStatusAndWritesNothing) {
  const ChuteColumn c = scene(5);
  const MomentumOperator op(c, kThesis);
  std::vector<double> u(5, 0.1), d(5, kDiameter), f(5, 2.0);
  u[3] = NAN;
  ColumnStatus status = op.add_rhs(u, 1, 0, d, f);
  EXPECT_EQ(status.code, ColumnStatus::Code::non_finite_velocity);
  EXPECT_EQ(status.cell, 3);
  u[3] = 0.1;
  d[1] = -1.0;
  status = op.add_rhs(u, 1, 0, d, f);
  EXPECT_EQ(status.code, ColumnStatus::Code::invalid_diameter);
  EXPECT_EQ(status.cell, 1);
  for (double v : f) EXPECT_EQ(v, 2.0);
  EXPECT_THROW(MomentumOperator(c, kThesis, 0.0), InputError);
  EXPECT_THROW(MomentumOperator(c, kThesis, NAN), InputError);
}

TEST(MomentumOperator, CellShearRateAndInertialNumberOfALinearProfile) {
  const ChuteColumn c = scene(10);
  const MomentumOperator op(c, kThesis);
  const double a = 200.0;  // u = a z: every face, including the base face, has gamma = a
  std::vector<double> u(10), d(10, kDiameter), shear(10), inertial(10);
  for (int j = 0; j < 10; ++j) u[j] = a * c.cell_centre(j);
  ASSERT_TRUE(op.shear_rate_cells(u, 1, 0, shear).ok());
  ASSERT_TRUE(op.inertial_number_cells(u, 1, 0, d, inertial).ok());
  for (int j = 0; j < 9; ++j) EXPECT_NEAR(shear[j], a, 1e-10);
  EXPECT_NEAR(shear[9], 0.5 * a, 1e-10);  // stress-free top face counts as zero shear
  for (int j = 0; j < 10; ++j) {
    const double p = 0.63 * 2000 * 9.81 * std::cos(c.inclination) * (c.depth - c.cell_centre(j));
    EXPECT_NEAR(inertial[j], kDiameter * shear[j] / std::sqrt(p / 2000), 1e-12 * inertial[j]);
  }
}

TEST(MomentumOperator, AnalyticJacobianMatchesFiniteDifferences) {
  const ChuteColumn c = scene(9);
  const double rho_bulk_dz2 = 0.63 * 2000 * c.cell_size() * c.cell_size();
  for (double gamma_r : {1e-3, 1.0, 50.0}) {
    const MomentumOperator op(c, kThesis, gamma_r);
    std::vector<double> u = bagnold_cells(c, kDiameter), d(9);
    for (int j = 0; j < 9; ++j) {
      u[j] *= 1.0 + 0.05 * std::sin(3.0 * j);  // still increasing: no zero-shear face
      d[j] = kDiameter * (1.0 + 0.2 * std::cos(j));
    }
    std::vector<double> lower(9), diag(9), upper(9), fd_lower, fd_diag, fd_upper;
    ASSERT_TRUE(op.jacobian(u, 1, 0, d, lower, diag, upper).ok());
    testing::ImplicitEuler(op, d).jacobian(u, fd_lower, fd_diag, fd_upper);
    const double scale = testing::ImplicitEuler::max_norm(fd_diag);
    for (int j = 0; j < 9; ++j) {
      EXPECT_NEAR(lower[j], fd_lower[j], 1e-6 * scale) << "gamma_r " << gamma_r << " j " << j;
      EXPECT_NEAR(diag[j], fd_diag[j], 1e-6 * scale) << "gamma_r " << gamma_r << " j " << j;
      EXPECT_NEAR(upper[j], fd_upper[j], 1e-6 * scale) << "gamma_r " << gamma_r << " j " << j;
    }
    EXPECT_EQ(lower[0], 0.0);
    EXPECT_EQ(upper[8], 0.0);
    // A face without shear (between cells 3 and 4): tau ~ mu_s p gamma / gamma_r, whose slope
    // central differences cannot resolve (the |gamma| in I makes tau'' jump): check it exactly.
    u[4] = u[3];
    ASSERT_TRUE(op.jacobian(u, 1, 0, d, lower, diag, upper).ok());
    const double expected = 0.176 * c.pressure_at(4 * c.cell_size()) / gamma_r / rho_bulk_dz2;
    EXPECT_NEAR(upper[3], expected, 1e-12 * expected);
    EXPECT_NEAR(lower[4], expected, 1e-12 * expected);
  }
}

// Steady state of the momentum equation from rest (pseudo-time backward Euler + Newton).
std::vector<double> steady_state(const ChuteColumn& c, double gamma_r,
                                 const std::vector<double>& d) {
  const MomentumOperator op(c, kThesis, gamma_r);
  testing::ImplicitEuler solver(op, d);
  std::vector<double> u(c.nz, 0.0);
  EXPECT_TRUE(solver.solve_steady(u, 1e-8)) << "nz " << c.nz << " gamma_r " << gamma_r;
  return u;
}

TEST(MomentumSteadyState, ReproducesBagnoldWithObservedOrder) {
  std::vector<double> errors, shear_errors;
  std::vector<int> sizes{25, 50, 100, 200, 400};
  double surface = 0.0;
  for (int nz : sizes) {
    const ChuteColumn c = scene(nz);
    const std::vector<double> u =
        steady_state(c, kDefaultRegularisationShearRate, std::vector<double>(nz, kDiameter));
    const std::vector<double> exact = bagnold_cells(c, kDiameter);
    surface = exact.back();
    double error = 0.0;
    for (int j = 0; j < nz; ++j) error = std::max(error, std::abs(u[j] - exact[j]));
    errors.push_back(error);
    // The cell shear rate handed to the segregation closures, against Bagnold's.
    const MomentumOperator op(c, kThesis);
    std::vector<double> shear(nz);
    ASSERT_TRUE(op.shear_rate_cells(u, 1, 0, shear).ok());
    const double C = hand_I(std::tan(c.inclination)) / kDiameter *
                     std::sqrt(0.63 * 9.81 * std::cos(c.inclination));
    double interior = 0.0;
    for (int j = 0; j < nz; ++j) {
      const double z = c.cell_centre(j), exact_shear = C * std::sqrt(c.depth - z);
      if (z < 0.8 * c.depth) interior = std::max(interior, std::abs(shear[j] - exact_shear));
    }
    shear_errors.push_back(interior);
    std::printf("nz %d: shear rate error (z < 0.8 h) %.3e 1/s, top cell %.3f vs %.3f 1/s\n", nz,
                interior, shear.back(), C * std::sqrt(c.depth - c.cell_centre(nz - 1)));
  }
  for (std::size_t k = 1; k < shear_errors.size(); ++k)
    EXPECT_GT(std::log2(shear_errors[k - 1] / shear_errors[k]), 1.8);
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    std::printf("nz %d -> %d: max error %.3e -> %.3e m/s, order %.3f\n", sizes[k - 1], sizes[k],
                errors[k - 1], errors[k], order);
    EXPECT_GT(order, 1.4);
  }
  EXPECT_LT(errors.back(), 1e-3 * surface);
}

TEST(MomentumSteadyState, MatchesTheFullyDevelopedModeForStratifiedDiameter) {
  std::vector<double> differences;
  for (int nz : {25, 50, 100, 200}) {
    const ChuteColumn c = scene(nz);
    std::vector<double> d(nz), shear(nz), developed(nz);
    for (int j = 0; j < nz; ++j) d[j] = 1.47e-3 / (1.0 + 0.6 * c.cell_centre(j) / c.depth);
    ASSERT_TRUE(fully_developed_flow(c, kThesis, d, shear, developed).ok());
    const std::vector<double> u = steady_state(c, kDefaultRegularisationShearRate, d);
    double difference = 0.0;
    for (int j = 0; j < nz; ++j) difference = std::max(difference, std::abs(u[j] - developed[j]));
    differences.push_back(difference);
  }
  for (std::size_t k = 1; k < differences.size(); ++k)
    EXPECT_GT(std::log2(differences[k - 1] / differences[k]), 1.4)
        << differences[k - 1] << " -> " << differences[k];
}

TEST(MomentumSteadyState, RegularisationErrorFollowsItsEstimate) {
  // For gamma >> gamma_r: delta u(z) = K gamma_r^2 (sqrt(h) - sqrt(h - z)) / C, with
  // K = tan(theta) / (I mu'(I)) and gamma_Bagnold = C sqrt(h - z) (docs/rheology.md).
  const int nz = 200;
  const ChuteColumn c = scene(nz);
  const std::vector<double> d(nz, kDiameter);
  const std::vector<double> reference = steady_state(c, 1e-3, d);
  const double t = std::tan(c.inclination), I = hand_I(t);
  const double mu_prime = 0.467 * 0.279 / ((0.279 + I) * (0.279 + I));
  const double K = t / (I * mu_prime);
  const double C = I / kDiameter * std::sqrt(0.63 * 9.81 * std::cos(c.inclination));
  const double z_top = c.cell_centre(nz - 1);
  double previous_deviation = 0.0;
  for (double gamma_r : {1.0, 2.0, 5.0}) {
    const std::vector<double> u = steady_state(c, gamma_r, d);
    const double excess = u.back() - reference.back();
    const double predicted =
        K * gamma_r * gamma_r * (std::sqrt(c.depth) - std::sqrt(c.depth - z_top)) / C;
    std::printf("gamma_r %.1f: surface excess %.4e m/s (%.3e relative), predicted %.4e\n", gamma_r,
                excess, excess / reference.back(), predicted);
    EXPECT_GT(excess, 0.0);
    const double deviation = std::abs(excess / predicted - 1.0);
    EXPECT_LT(deviation, 0.025) << "gamma_r " << gamma_r;
    EXPECT_GT(deviation, previous_deviation);  // the estimate is asymptotic as gamma_r -> 0
    previous_deviation = deviation;
  }
}

TEST(MomentumTransient, ArrestsBelowMuS) {
  // theta = 5 deg < atan(mu_s). While the base shears (gamma >> gamma_r), tau_base >= mu_s
  // p(0), so the depth-averaged velocity falls at least at g cos(theta) (mu_s - tan(theta)):
  // the bed is arrested by T = u_mean(0) / (g cos (mu_s - tan)). Afterwards it creeps with
  // |gamma_dot| <= gamma_r tan / sqrt(mu_s^2 - tan^2) (the regularisation's footprint).
  const int nz = 40;
  const ChuteColumn c = scene(nz, 5.0);
  const double gamma_r = kDefaultRegularisationShearRate;
  const MomentumOperator op(c, kThesis, gamma_r);
  testing::ImplicitEuler solver(op, std::vector<double>(nz, kDiameter));
  std::vector<double> u = bagnold_cells(scene(nz, 15.0), kDiameter);  // flowing at 15 deg
  const double t = std::tan(c.inclination);
  const double mean0 = std::accumulate(u.begin(), u.end(), 0.0) / nz;
  const double arrest_bound = mean0 / (9.81 * std::cos(c.inclination) * (0.176 - t));
  const double creep_bound = c.depth * gamma_r * t / std::sqrt(0.176 * 0.176 - t * t);
  const int steps = 250;
  const double dt = 1.2 * arrest_bound / steps;
  double previous_mean = mean0;
  for (int n = 0; n < steps; ++n) {
    ASSERT_TRUE(solver.advance(u, dt)) << "step " << n;
    const double mean = std::accumulate(u.begin(), u.end(), 0.0) / nz;
    EXPECT_LE(mean, previous_mean + 1e-15);
    previous_mean = mean;
  }
  const double peak = testing::ImplicitEuler::max_norm(u);
  std::printf(
      "arrest: u_mean(0) = %.3f m/s, bound T = %.3f s; after 1.2 T max u = %.3e m/s "
      "(creep bound %.3e)\n",
      mean0, arrest_bound, peak, creep_bound);
  EXPECT_LE(peak, creep_bound * (1 + 1e-6));
  EXPECT_GT(peak, 0.5 * creep_bound);  // it creeps: the regularisation is not exact rest
  for (double v : u) EXPECT_GE(v, 0.0);
}

}  // namespace
}  // namespace polyseg::rheology
