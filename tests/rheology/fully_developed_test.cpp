// Mode (a), the fully developed flow: exact Bagnold profile for uniform d, second-order
// convergence for a smooth stratified d(z) against an analytic solution, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "polyseg/rheology/errors.hpp"
#include "polyseg/rheology/fully_developed.hpp"

namespace polyseg::rheology {
namespace {

constexpr double kPi = std::numbers::pi;
const MuIParameters kThesis{0.176, 0.643, 0.279};

ChuteColumn scene(int nz, double degrees = 30.0) {
  return {nz, 0.015, degrees * kPi / 180.0, 2000.0, 0.63, 9.81};
}

// I_theta sqrt(nu g cos(theta)), computed by hand from Eq. 2.41.
double shear_scale(const ChuteColumn& column) {
  const double t = std::tan(column.inclination);
  const double I = 0.279 * (t - 0.176) / (0.643 - t);
  return I * std::sqrt(column.solid_fraction * column.gravity * std::cos(column.inclination));
}

TEST(FullyDeveloped, UniformDiameterIsBagnoldToRoundOff) {
  const double d = 1.25e-3;
  for (int nz : {1, 2, 7, 50, 150, 1000}) {
    const ChuteColumn column = scene(nz);
    std::vector<double> diameter(nz, d), shear(nz), velocity(nz);
    ASSERT_TRUE(fully_developed_flow(column, kThesis, diameter, shear, velocity).ok());
    const double S = shear_scale(column), h = column.depth;
    const double surface = 2.0 / 3.0 * S / d * std::pow(h, 1.5);
    for (int j = 0; j < nz; ++j) {
      const double z = column.cell_centre(j);
      const double u = 2.0 / 3.0 * S / d * (std::pow(h, 1.5) - std::pow(h - z, 1.5));
      EXPECT_NEAR(velocity[j], u, 1e-13 * surface) << "nz " << nz << " cell " << j;
      EXPECT_NEAR(shear[j], S / d * std::sqrt(h - z), 1e-13 * S / d * std::sqrt(h));
    }
  }
}

// 1/d(z) = (1 + beta z / h) / d0 (fines on top): gamma_dot = (S/d0) sqrt(h-z) (1 + beta z/h),
// u(z) = (S/d0) [ (2/3)(h^1.5 - w^1.5) + (beta/h) ((2/3) h (h^1.5 - w^1.5) - (2/5)(h^2.5 - w^2.5))
// ] with w = h - z (from int z' sqrt(h - z') dz' = int (h - w) sqrt(w) dw).
double stratified_velocity(const ChuteColumn& c, double d0, double beta, double z) {
  const double h = c.depth, w = c.depth - z;
  const double first = 2.0 / 3.0 * (std::pow(h, 1.5) - std::pow(w, 1.5));
  const double second = 2.0 / 3.0 * h * (std::pow(h, 1.5) - std::pow(w, 1.5)) -
                        2.0 / 5.0 * (std::pow(h, 2.5) - std::pow(w, 2.5));
  return shear_scale(c) / d0 * (first + beta / h * second);
}

TEST(FullyDeveloped, StratifiedDiameterConvergesAtSecondOrder) {
  const double d0 = 1.47e-3, beta = 0.6;  // d from 1.47 mm at the base to 0.92 mm on top
  std::vector<double> errors;
  for (int nz : {20, 40, 80, 160, 320}) {
    const ChuteColumn column = scene(nz);
    std::vector<double> diameter(nz), shear(nz), velocity(nz);
    for (int j = 0; j < nz; ++j)
      diameter[j] = d0 / (1.0 + beta * column.cell_centre(j) / column.depth);
    ASSERT_TRUE(fully_developed_flow(column, kThesis, diameter, shear, velocity).ok());
    double error = 0.0;
    for (int j = 0; j < nz; ++j) {
      const double z = column.cell_centre(j);
      error = std::max(error, std::abs(velocity[j] - stratified_velocity(column, d0, beta, z)));
      // The shear rate is pointwise at the centre, where d_j = d(z_j): exact.
      EXPECT_NEAR(shear[j], shear_scale(column) * std::sqrt(column.depth - z) / diameter[j],
                  1e-12 * shear[0]);
    }
    errors.push_back(error);
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    EXPECT_GT(order, 1.9) << "refinement " << k << ": errors " << errors[k - 1] << " -> "
                          << errors[k];
    EXPECT_LT(order, 2.1);
  }
  EXPECT_LT(errors.back(), 1e-5 * stratified_velocity(scene(1), d0, beta, 0.015));
}

TEST(FullyDeveloped, InvalidDiameterIsAStatusAndOutputsStayFinite) {
  const ChuteColumn column = scene(4);
  std::vector<double> diameter{1e-3, 1e-3, 0.0, 1e-3}, shear(4, 7.0), velocity(4, 7.0);
  const ColumnStatus status = fully_developed_flow(column, kThesis, diameter, shear, velocity);
  EXPECT_EQ(status.code, ColumnStatus::Code::invalid_diameter);
  EXPECT_EQ(status.cell, 2);
  for (double v : shear) EXPECT_EQ(v, 0.0);
  for (double v : velocity) EXPECT_EQ(v, 0.0);
  diameter[2] = std::nan("");
  EXPECT_EQ(fully_developed_flow(column, kThesis, diameter, shear, velocity).cell, 2);
  std::vector<double> short_span(3);
  EXPECT_THROW((void)fully_developed_flow(column, kThesis, diameter, short_span, velocity),
               InputError);
}

TEST(FullyDeveloped, NoSteadyFlowOutsideTheRange) {
  std::vector<double> diameter(10, 1e-3), shear(10), velocity(10);
  for (double degrees : {5.0, 9.9, 32.8, 45.0}) {
    try {
      (void)fully_developed_flow(scene(10, degrees), kThesis, diameter, shear, velocity);
      FAIL() << degrees << " deg must throw";
    } catch (const NoSteadyFlow& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("9.98 deg < theta < 32.74 deg"), std::string::npos) << message;
      EXPECT_NE(message.find(degrees < 10 ? "arrests" : "accelerates"), std::string::npos)
          << message;
    }
  }
  EXPECT_THROW((void)bagnold_velocity(scene(10, 40.0), kThesis, 1e-3, 0.01), NoSteadyFlow);
  EXPECT_THROW((void)bagnold_shear_rate(scene(10, 5.0), kThesis, 1e-3, 0.01), NoSteadyFlow);
}

TEST(FullyDeveloped, BagnoldRejectsPointsOutsideTheBed) {
  EXPECT_THROW((void)bagnold_velocity(scene(10), kThesis, 1e-3, 0.016), InputError);
  EXPECT_THROW((void)bagnold_velocity(scene(10), kThesis, 1e-3, -1e-9), InputError);
  EXPECT_THROW((void)bagnold_velocity(scene(10), kThesis, 0.0, 0.01), InputError);
  EXPECT_EQ(bagnold_velocity(scene(10), kThesis, 1e-3, 0.0), 0.0);
  EXPECT_EQ(bagnold_shear_rate(scene(10), kThesis, 1e-3, 0.015), 0.0);
}

}  // namespace
}  // namespace polyseg::rheology
