// Conversions between moments, quadratures, weighted nodes and mean sizes.
#include <gtest/gtest.h>

#include <vector>

#include "polyseg/pbe/quadrature.hpp"
#include "test_helpers.hpp"

namespace {

using namespace polyseg::pbe;
using polyseg::pbe::testing::expect_input_error;

TEST(Quadrature, MomentsAreWeightedPowerSums) {
  const std::vector<double> phi = {0.25, 0.75}, xi = {1.0, 2.0};
  std::vector<double> m(4);
  moments_from_quadrature(phi, xi, m);
  EXPECT_EQ(m, (std::vector<double>{1.0, 1.75, 3.25, 6.25}));
}

TEST(Quadrature, WeightedNodesRoundTrip) {
  const std::vector<double> phi = {0.25, 0.75}, xi = {1.0, 2.0};
  std::vector<double> sigma(2), back(2);
  weighted_nodes(phi, xi, sigma);
  EXPECT_EQ(sigma, (std::vector<double>{0.25, 1.5}));
  EXPECT_EQ(nodes_from_weighted(phi, sigma, back, 1e-12, -1.0), 0);
  EXPECT_EQ(back, xi);
}

TEST(Quadrature, UndefinedNodesGetTheFallback) {
  const std::vector<double> phi = {0.0, 0.5}, sigma = {1e-30, 1.0};
  std::vector<double> xi(2);
  EXPECT_EQ(nodes_from_weighted(phi, sigma, xi, 1e-12, 7.0), 1);
  EXPECT_EQ(xi, (std::vector<double>{7.0, 2.0}));
}

TEST(Quadrature, MeanDiameterAndMomentRatios) {
  const std::vector<double> m = {2.0, 3.0, 6.0};
  EXPECT_DOUBLE_EQ(mean_diameter(m), 1.5);
  EXPECT_DOUBLE_EQ(moment_ratio(m, 1), 2.0);
  expect_input_error([&] { moment_ratio(m, 2); }, {"M_0..M_3"});
  expect_input_error([] { mean_diameter(std::vector<double>{0.0, 1.0}); }, {"M_0 = ", "positive"});
}

}  // namespace
