// The Golub-Welsch paths against each other and against a long-double solve: the hot path
// (closed form for n = 2, bracketed root finding for n = 3, 4, first-row QL beyond), QL alone
// and Eigen's SelfAdjointEigenSolver::computeFromTridiagonal.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "moment_space.hpp"

namespace {

using namespace polyseg::pbe;
using detail::JacobiEigenPath;
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

/// Nodes and weights of the Jacobi matrix (given in double) by Eigen's solver in long double.
void long_double_gauss(const double* a, const double* b, int n, long double* nodes,
                       long double* weights) {
  using Matrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  Vector diagonal(n), offdiagonal(n - 1);
  for (int k = 0; k < n; ++k) diagonal[k] = a[k];
  for (int k = 1; k < n; ++k) offdiagonal[k - 1] = std::sqrt(static_cast<long double>(b[k]));
  Eigen::SelfAdjointEigenSolver<Matrix> solver;
  solver.computeFromTridiagonal(diagonal, offdiagonal, Eigen::ComputeEigenvectors);
  for (int k = 0; k < n; ++k) {
    nodes[k] = solver.eigenvalues()[k];
    weights[k] = solver.eigenvectors()(0, k) * solver.eigenvectors()(0, k);
  }
}

/// Max node error in units of eps ||T|| and max absolute weight error in units of eps.
struct PathErrors {
  double node = 0.0, weight = 0.0;
};

PathErrors path_errors(const double* a, const double* b, int n, const long double* nodes,
                       const long double* weights, JacobiEigenPath path) {
  double norm = 0.0;
  for (int k = 0; k < n; ++k)
    norm = std::max(norm, std::abs(a[k]) + (k > 0 ? std::sqrt(b[k]) : 0.0) +
                              (k + 1 < n ? std::sqrt(b[k + 1]) : 0.0));
  double x[kMaxNodes], w[kMaxNodes];
  EXPECT_TRUE(detail::gauss_from_jacobi(a, b, n, x, w, path));
  PathErrors errors;
  for (int k = 0; k < n; ++k) {
    errors.node = std::max(errors.node, static_cast<double>(std::abs(x[k] - nodes[k]) / norm));
    errors.weight = std::max(errors.weight, static_cast<double>(std::abs(w[k] - weights[k])));
  }
  errors.node /= kEpsilon;
  errors.weight /= kEpsilon;
  return errors;
}

/// Random 3 x 3 and 4 x 4 Jacobi matrices of one kind.
enum class JacobiFamily { moment_like, wide_offdiagonals, clustered, large_coupling, alternating };

void random_jacobi(JacobiFamily family, std::mt19937& random, int n, double* a, double* b) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  b[0] = 1.0;
  for (int k = 0; k < n; ++k) {
    const bool off = k > 0;
    switch (family) {
      case JacobiFamily::moment_like:  // scaled recurrences of PSD moments
        a[k] = -1.0 + 2.0 * unit(random);
        if (off) b[k] = 0.1 + 2.0 * unit(random);
        break;
      case JacobiFamily::wide_offdiagonals:  // tiny (nearly decoupled) to huge b_k
        a[k] = -3.0 + 6.0 * unit(random);
        if (off) b[k] = std::pow(10.0, -30.0 + 34.0 * unit(random));
        break;
      case JacobiFamily::clustered:  // clustered eigenvalues
        a[k] = 1.0 + 1e-6 * unit(random);
        if (off) b[k] = std::pow(10.0, -16.0 + 10.0 * unit(random));
        break;
      case JacobiFamily::large_coupling:  // b_k up to 1e6 the diagonal
        a[k] = -1.0 + 2.0 * unit(random);
        if (off) b[k] = std::pow(10.0, -2.0 + 8.0 * unit(random));
        break;
      case JacobiFamily::alternating:  // Wilkinson-like pairs of close eigenvalues
        a[k] = (k % 2) * 1e-3 * unit(random);
        if (off) b[k] = std::pow(10.0, -8.0 + 8.0 * unit(random));
        break;
    }
  }
}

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

TEST(GolubWelsch, RootFindingIsAtLeastAsAccurateAsQlForThreeAndFourNodes) {
  // The worst errors of the hot path and of QL against the long-double solve, per family and
  // per decade of the smallest eigenvalue gap (the weights' conditioning): the hot path may not
  // be worse (4 eps of slack for ties). Each node also within 8 eps ||T|| (backward stability).
  const JacobiFamily families[] = {JacobiFamily::moment_like, JacobiFamily::wide_offdiagonals,
                                   JacobiFamily::clustered, JacobiFamily::large_coupling,
                                   JacobiFamily::alternating};
  for (const JacobiFamily family : families) {
    std::mt19937 random(100 + static_cast<int>(family));
    constexpr int kDecades = 12;
    std::array<PathErrors, kDecades> fast{}, ql{};
    for (int trial = 0; trial < 4000; ++trial) {
      const int n = 3 + trial % 2;
      double a[4], b[4];
      random_jacobi(family, random, n, a, b);
      long double nodes[4], weights[4];
      long_double_gauss(a, b, n, nodes, weights);
      double norm = 0.0, gap = 1.0;
      for (int k = 0; k < n; ++k) norm = std::max(norm, static_cast<double>(std::abs(nodes[k])));
      for (int k = 1; k < n; ++k)
        gap = std::min(gap, static_cast<double>(nodes[k] - nodes[k - 1]) / norm);
      const int decade = std::clamp(static_cast<int>(-std::log10(gap)), 0, kDecades - 1);
      const PathErrors f = path_errors(a, b, n, nodes, weights, JacobiEigenPath::fast);
      const PathErrors q = path_errors(a, b, n, nodes, weights, JacobiEigenPath::ql);
      EXPECT_LE(f.node, 8.0) << "family " << static_cast<int>(family) << " trial " << trial;
      fast[decade].node = std::max(fast[decade].node, f.node);
      fast[decade].weight = std::max(fast[decade].weight, f.weight);
      ql[decade].node = std::max(ql[decade].node, q.node);
      ql[decade].weight = std::max(ql[decade].weight, q.weight);
    }
    for (int decade = 0; decade < kDecades; ++decade) {
      const std::string where = "family " + std::to_string(static_cast<int>(family)) + ", gap 1e-" +
                                std::to_string(decade + 1) + "..1e-" + std::to_string(decade);
      EXPECT_LE(fast[decade].node, ql[decade].node + 4.0) << where;
      EXPECT_LE(fast[decade].weight, ql[decade].weight + 4.0) << where;
    }
  }
}

TEST(GolubWelsch, RootFindingCertifiesMomentLikeMatrices) {
  // The hot path must actually be taken where it matters: on the scaled Jacobi matrices of
  // PSD moments it certifies its result (else QL runs, correct but slower).
  std::mt19937 random(31);
  int certified = 0;
  constexpr int kTrials = 20000;
  for (int trial = 0; trial < kTrials; ++trial) {
    const int n = 3 + trial % 2;
    double a[4], b[4], nodes[4], weights[4];
    random_jacobi(JacobiFamily::moment_like, random, n, a, b);
    certified += detail::few_node_gauss(a, b, n, nodes, weights);
  }
  EXPECT_GE(certified, kTrials - kTrials / 1000);
  // Classical recurrences in the inverter's scaled coordinate: Laguerre (Gamma(4)), Legendre
  // (U(0,1)), Hermite (N(0,1)).
  for (int n : {3, 4}) {
    double laguerre_a[4], laguerre_b[4], legendre_a[4], legendre_b[4], hermite_a[4], hermite_b[4];
    for (int k = 0; k < n; ++k) {
      laguerre_a[k] = (2.0 * k + 4.0 - 4.0) / 2.0;
      laguerre_b[k] = k * (k + 3.0) / 4.0;
      legendre_a[k] = 0.0;
      legendre_b[k] = 12.0 * k * k / (4.0 * (4.0 * k * k - 1.0));
      hermite_a[k] = 0.0;
      hermite_b[k] = k;
    }
    double nodes[4], weights[4];
    EXPECT_TRUE(detail::few_node_gauss(laguerre_a, laguerre_b, n, nodes, weights)) << n;
    EXPECT_TRUE(detail::few_node_gauss(legendre_a, legendre_b, n, nodes, weights)) << n;
    EXPECT_TRUE(detail::few_node_gauss(hermite_a, hermite_b, n, nodes, weights)) << n;
  }
}

TEST(GolubWelsch, DecoupledJacobiMatricesFallBackCorrectly) {
  // b_k = 0 or denormal: the matrix splits; the weights of the lower blocks vanish.
  const double a[4] = {0.5, -1.0, 2.0, 0.25};
  for (const double tiny : {0.0, 1e-310, 1e-200}) {
    for (int split = 1; split < 4; ++split) {
      double b[4] = {1.0, 0.7, 1.3, 0.4};
      b[split] = tiny;
      for (int n : {3, 4}) {
        if (split >= n) continue;
        double nodes[4], weights[4], reference_nodes[4], reference_weights[4];
        ASSERT_TRUE(detail::gauss_from_jacobi(a, b, n, nodes, weights));
        ASSERT_TRUE(detail::gauss_from_jacobi(a, b, n, reference_nodes, reference_weights,
                                              JacobiEigenPath::eigen));
        double sum = 0.0;
        for (int k = 0; k < n; ++k) {
          EXPECT_NEAR(nodes[k], reference_nodes[k], 1e-14) << n << " " << split << " " << tiny;
          EXPECT_NEAR(weights[k], reference_weights[k], 1e-14) << n << " " << split;
          sum += weights[k];
        }
        EXPECT_NEAR(sum, 1.0, 1e-14);
      }
    }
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
