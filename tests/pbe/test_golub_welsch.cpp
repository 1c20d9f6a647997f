// The fast Golub-Welsch path (closed form for n = 2, rational QL + Christoffel weights) against
// Eigen's SelfAdjointEigenSolver::computeFromTridiagonal on the same Jacobi matrices.
#include <gtest/gtest.h>

#include <random>

#include "moment_space.hpp"

namespace {

using namespace polyseg::pbe;
using detail::JacobiEigenPath;

TEST(GolubWelsch, FastPathAgreesWithEigensSolver) {
  std::mt19937 random(2024);
  std::uniform_real_distribution<double> diagonal(-3.0, 3.0);
  std::uniform_real_distribution<double> log_offdiagonal(-12.0, 1.0);
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 2 + trial % (kMaxNodes - 1);
    double a[kMaxNodes + 1], b[kMaxNodes + 1];
    for (int k = 0; k < n; ++k) {
      a[k] = diagonal(random);
      b[k] = k == 0 ? 1.0 : std::pow(10.0, log_offdiagonal(random));
    }
    double fast_nodes[kMaxNodes], fast_weights[kMaxNodes];
    double eigen_nodes[kMaxNodes], eigen_weights[kMaxNodes];
    ASSERT_TRUE(detail::gauss_from_jacobi(a, b, n, fast_nodes, fast_weights));
    ASSERT_TRUE(
        detail::gauss_from_jacobi(a, b, n, eigen_nodes, eigen_weights, JacobiEigenPath::eigen));
    double norm = 0.0, weight_sum = 0.0;
    for (int k = 0; k < n; ++k) norm = std::max(norm, std::abs(a[k]) + 2 * std::sqrt(b[k]));
    for (int k = 0; k < n; ++k) {
      EXPECT_NEAR(fast_nodes[k], eigen_nodes[k], 1e-13 * norm) << "n=" << n << " k=" << k;
      // Weights: absolute agreement (tiny weights of nearly decoupled blocks are only
      // defined to within the eigenvector accuracy).
      EXPECT_NEAR(fast_weights[k], eigen_weights[k], 1e-11) << "n=" << n << " k=" << k;
      if (k > 0) {
        EXPECT_LE(fast_nodes[k - 1], fast_nodes[k]);
      }
      weight_sum += fast_weights[k];
    }
    EXPECT_NEAR(weight_sum, 1.0, 1e-13);
  }
}

TEST(GolubWelsch, TwoByTwoClosedFormIsExact) {
  // [[0, 1], [1, 0]]: nodes -1, 1, weights 1/2.
  const double a[2] = {0.0, 0.0}, b[2] = {1.0, 1.0};
  double nodes[2], weights[2];
  ASSERT_TRUE(detail::gauss_from_jacobi(a, b, 2, nodes, weights));
  EXPECT_DOUBLE_EQ(nodes[0], -1.0);
  EXPECT_DOUBLE_EQ(nodes[1], 1.0);
  EXPECT_DOUBLE_EQ(weights[0], 0.5);
  EXPECT_DOUBLE_EQ(weights[1], 0.5);
}

}  // namespace
