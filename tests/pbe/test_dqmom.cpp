// DQMOM source terms: Eq. 5.20 in original coordinates, the closed form of Eq. 5.21, the
// condition number and the degenerate cases.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "polyseg/pbe/dqmom.hpp"
#include "test_helpers.hpp"

namespace {

using namespace polyseg::pbe;
using polyseg::pbe::testing::expect_input_error;
using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using LongVector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

/// General solve of Eq. 5.20: the 2n x 2n matrix in the coordinate eta = (xi - centre) / half
/// (nodes in [-1, 1], where it is well conditioned), long double, full-pivot LU; mapped back
/// by c^sigma = half c^sigma_eta + centre c^phi, chi_eta = chi / half^2.
void general_solve(const std::vector<double>& xi, const std::vector<double>& chi,
                   std::vector<double>& c_phi, std::vector<double>& c_sigma) {
  const int n = static_cast<int>(xi.size());
  const auto [low, high] = std::minmax_element(xi.begin(), xi.end());
  const long double centre = 0.5L * (*low + *high), half = 0.5L * (*high - *low);
  LongMatrix matrix = LongMatrix::Zero(2 * n, 2 * n);
  LongVector rhs = LongVector::Zero(2 * n);
  for (int k = 0; k < 2 * n; ++k)
    for (int a = 0; a < n; ++a) {
      const long double eta = (xi[a] - centre) / half;
      matrix(k, a) = (1 - k) * std::pow(eta, k);
      matrix(k, n + a) = k == 0 ? 0.0L : k * std::pow(eta, k - 1);
      if (k >= 2) rhs[k] += k * (k - 1) * (chi[a] / (half * half)) * std::pow(eta, k - 2);
    }
  const LongVector solution = matrix.fullPivLu().solve(rhs);
  c_phi.resize(n);
  c_sigma.resize(n);
  for (int a = 0; a < n; ++a) {
    c_phi[a] = static_cast<double>(solution[a]);
    c_sigma[a] = static_cast<double>(half * solution[n + a] + centre * solution[a]);
  }
}

/// Largest relative residual of the 2n equations of Eq. 5.20, each relative to the sum of
/// the magnitudes of its terms.
double eq520_residual(const std::vector<double>& xi, const std::vector<double>& chi,
                      const NodeVector& c_phi, const NodeVector& c_sigma) {
  const int n = static_cast<int>(xi.size());
  double worst = 0.0;
  for (int k = 0; k < 2 * n; ++k) {
    long double residual = 0, magnitude = 0;
    for (int a = 0; a < n; ++a) {
      const long double x = xi[a];
      const long double terms[3] = {(1 - k) * std::pow(x, k) * c_phi[a],
                                    k == 0 ? 0.0L : k * std::pow(x, k - 1) * c_sigma[a],
                                    k < 2 ? 0.0L : -k * (k - 1) * chi[a] * std::pow(x, k - 2)};
      for (long double term : terms) {
        residual += term;
        magnitude += std::abs(term);
      }
    }
    if (magnitude > 0) worst = std::max(worst, static_cast<double>(std::abs(residual) / magnitude));
  }
  return worst;
}

TEST(Dqmom, ClosedFormOfEq521MatchesTheGeneralSolve) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> node(0.2, 3.0), gap(0.3, 2.0), chi(0.0, 1e-3);
  for (int trial = 0; trial < 200; ++trial) {
    const double first = node(random);
    const std::vector<double> xi = {first, first + gap(random)};
    const std::vector<double> x = {chi(random), chi(random)};
    std::vector<double> c_phi, c_sigma;
    general_solve(xi, x, c_phi, c_sigma);
    double closed_phi = 0, closed_sigma = 0;
    dqmom_two_node_closed_form(xi[0], xi[1], x[0], x[1], closed_phi, closed_sigma);
    const double scale_phi = std::abs(c_phi[0]) + 1e-300, scale_sigma = std::abs(c_sigma[0]);
    EXPECT_NEAR(closed_phi, c_phi[0], 1e-10 * scale_phi);
    EXPECT_NEAR(-closed_phi, c_phi[1], 1e-10 * scale_phi);
    EXPECT_NEAR(closed_sigma, c_sigma[0], 1e-10 * scale_sigma);
    EXPECT_NEAR(-closed_sigma, c_sigma[1], 1e-10 * scale_sigma);

    DqmomSolver solver;
    solver.compute(std::vector<double>{0.4, 0.6}, xi, x);
    ASSERT_EQ(solver.info(), DqmomStatus::solved);
    EXPECT_NEAR(solver.c_phi()[0], c_phi[0], 1e-12 * scale_phi);
    EXPECT_NEAR(solver.c_sigma()[0], c_sigma[0], 1e-12 * scale_sigma);
    EXPECT_NEAR(solver.c_sigma()[1], c_sigma[1], 1e-12 * scale_sigma);
  }
}

TEST(Dqmom, SourcesSatisfyEq520InOriginalCoordinates) {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int n = 1; n <= 8; ++n)
    for (int trial = 0; trial < 100; ++trial) {
      std::vector<double> phi(n), xi(n), chi(n);
      double x = 0.3 + unit(random);
      for (int a = 0; a < n; ++a) {
        x += 0.05 + 0.5 * unit(random);
        xi[a] = x;
        phi[a] = 0.01 + unit(random);
        chi[a] = 1e-4 * unit(random) * phi[a];
      }
      std::shuffle(xi.begin(), xi.end(), random);  // the solver must not need sorted nodes
      DqmomSolver solver;
      solver.compute(phi, xi, chi);
      ASSERT_EQ(solver.info(), DqmomStatus::solved) << n << " cond " << solver.condition();
      EXPECT_LT(eq520_residual(xi, chi, solver.c_phi(), solver.c_sigma()), 1e-12)
          << "n=" << n << " cond " << solver.condition();
      if (n == 1) continue;  // no sources (SingleNodeHasNoSources)
      std::vector<double> c_phi, c_sigma;
      general_solve(xi, chi, c_phi, c_sigma);
      // Forward error bound: condition x (1 + |centre| / half) from mapping c^sigma back.
      const auto [low, high] = std::minmax_element(xi.begin(), xi.end());
      const double offset = std::abs(*low + *high) / (*high - *low);
      const double tolerance = 1e-14 * solver.condition() * (1 + offset);
      for (int a = 0; a < n; ++a) {
        EXPECT_NEAR(solver.c_phi()[a], c_phi[a], tolerance * solver.c_phi().cwiseAbs().maxCoeff())
            << n;
        EXPECT_NEAR(solver.c_sigma()[a], c_sigma[a],
                    tolerance * solver.c_sigma().cwiseAbs().maxCoeff())
            << n;
      }
    }
}

TEST(Dqmom, NodeSourceFollowsEq524) {
  const std::vector<double> phi = {0.3, 0.5, 0.2}, xi = {0.8, 1.2, 2.0};
  const std::vector<double> chi = {1e-4, 3e-4, 2e-4}, psi = {1e-5, -2e-5, 4e-5};
  DqmomSolver solver;
  solver.compute(phi, xi, chi, psi);
  ASSERT_EQ(solver.info(), DqmomStatus::solved);
  for (int a = 0; a < 3; ++a) {
    const double expected = (solver.c_sigma()[a] - xi[a] * solver.c_phi()[a] + 2 * psi[a]) / phi[a];
    EXPECT_NEAR(solver.c_xi()[a], expected, 1e-12 * std::abs(expected));
  }
}

TEST(Dqmom, ConditionIsTheExactOneNormConditionNumberOfTheScaledSystem) {
  const std::vector<std::vector<double>> node_sets = {
      {1.0, 2.0}, {0.5, 1.0, 3.0}, {0.9, 1.0, 1.1, 2.0}, {1, 2, 3, 4, 5, 6}, {1.0, 1.001, 2.0}};
  for (const auto& xi : node_sets) {
    const int m = static_cast<int>(xi.size());
    const double centre = 0.5 * (xi.front() + xi.back()), half = 0.5 * (xi.back() - xi.front());
    LongMatrix matrix = LongMatrix::Zero(2 * m, 2 * m);
    for (int k = 0; k < 2 * m; ++k)
      for (int a = 0; a < m; ++a) {
        const long double eta = (xi[a] - centre) / half;
        const long double scale = 1.0L / std::max(1, k);
        matrix(k, a) = (1 - k) * std::pow(eta, k) * scale;
        matrix(k, m + a) = k == 0 ? 0.0L : k * std::pow(eta, k - 1) * scale;
      }
    const LongMatrix inverse = matrix.fullPivLu().inverse();
    const long double exact = matrix.cwiseAbs().colwise().sum().maxCoeff() *
                              inverse.cwiseAbs().colwise().sum().maxCoeff();
    DqmomSolver solver;
    solver.compute(std::vector<double>(m, 1.0 / m), xi, std::vector<double>(m, 1e-4));
    EXPECT_NEAR(solver.condition(), static_cast<double>(exact), 1e-9 * static_cast<double>(exact))
        << "m=" << m;
  }
}

TEST(Dqmom, SingleNodeHasNoSources) {
  DqmomSolver solver;
  solver.compute(std::vector<double>{1.0}, std::vector<double>{1.5}, std::vector<double>{1e-3});
  EXPECT_EQ(solver.info(), DqmomStatus::solved);
  EXPECT_EQ(solver.size(), 1);
  EXPECT_EQ(solver.c_phi()[0], 0.0);
  EXPECT_EQ(solver.c_sigma()[0], 0.0);
  EXPECT_EQ(solver.c_xi()[0], 0.0);
  EXPECT_EQ(solver.condition(), 1.0);
}

TEST(Dqmom, CoincidentNodesAreMergedIntoOneClusterWithoutSources) {
  DqmomSolver solver;
  solver.compute(std::vector<double>{0.5, 0.5}, std::vector<double>{1.2, 1.2},
                 std::vector<double>{1e-3, 2e-3});
  EXPECT_EQ(solver.info(), DqmomStatus::merged);
  EXPECT_EQ(solver.clusters(), 1);
  for (int a = 0; a < 2; ++a) {
    EXPECT_EQ(solver.c_phi()[a], 0.0);
    EXPECT_EQ(solver.c_sigma()[a], 0.0);
    EXPECT_EQ(solver.c_xi()[a], 0.0);
  }
}

TEST(Dqmom, NearlyCoincidentNodesShareTheirClustersSources) {
  const std::vector<double> phi = {0.2, 0.3, 0.5}, xi = {1.0, 1.0 + 1e-9, 2.0};
  const std::vector<double> chi = {1e-4, 2e-4, 5e-4};
  DqmomSolver solver;
  solver.compute(phi, xi, chi);
  EXPECT_EQ(solver.info(), DqmomStatus::merged);
  EXPECT_EQ(solver.clusters(), 2);
  // The cluster: weight 0.5 at the weighted mean node, chi summed.
  const double cluster_node = (0.2 * 1.0 + 0.3 * (1.0 + 1e-9)) / 0.5;
  double c_phi1 = 0, c_sigma1 = 0;
  dqmom_two_node_closed_form(cluster_node, 2.0, 3e-4, 5e-4, c_phi1, c_sigma1);
  EXPECT_NEAR(solver.c_phi()[0] + solver.c_phi()[1], c_phi1, 1e-9 * std::abs(c_phi1));
  EXPECT_NEAR(solver.c_phi()[0] / solver.c_phi()[1], 0.2 / 0.3, 1e-12);
  EXPECT_NEAR(solver.c_sigma()[0] + solver.c_sigma()[1], c_sigma1, 1e-9 * std::abs(c_sigma1));
  EXPECT_NEAR(solver.c_phi()[2], -c_phi1, 1e-9 * std::abs(c_phi1));
  for (int a = 0; a < 3; ++a) EXPECT_TRUE(std::isfinite(solver.c_xi()[a]));
}

TEST(Dqmom, IllConditionedSystemsMergeTheirClosestPair) {
  // Condition ~3.5e13 with the pair 1e-4 apart: beyond 1 / min_rcond = 1e6 the pair merges,
  // within the default 1e14 the system is solved.
  const std::vector<double> phi = {0.25, 0.25, 0.25, 0.25}, xi = {1.0, 1.5, 1.5001, 2.0};
  const std::vector<double> chi(4, 1e-4);
  DqmomSolver strict(1e-6, 1e-6);
  strict.compute(phi, xi, chi);
  EXPECT_EQ(strict.info(), DqmomStatus::merged);
  EXPECT_EQ(strict.clusters(), 3);
  EXPECT_LE(strict.condition(), 1e6);
  // The merged pair shares the sources of its cluster (node 1.50005, chi 2e-4) equally.
  EXPECT_DOUBLE_EQ(strict.c_phi()[1], strict.c_phi()[2]);
  EXPECT_NE(strict.c_phi()[1], 0.0);
  const std::vector<double> cluster_xi = {1.0, 1.50005, 2.0}, cluster_chi = {1e-4, 2e-4, 1e-4};
  std::vector<double> cluster_phi, cluster_sigma;
  general_solve(cluster_xi, cluster_chi, cluster_phi, cluster_sigma);
  EXPECT_NEAR(strict.c_phi()[1] + strict.c_phi()[2], cluster_phi[1],
              1e-9 * std::abs(cluster_phi[1]));
  EXPECT_NEAR(strict.c_sigma()[1] + strict.c_sigma()[2], cluster_sigma[1],
              1e-9 * std::abs(cluster_sigma[1]));
  EXPECT_NEAR(strict.c_phi()[0], cluster_phi[0], 1e-9 * std::abs(cluster_phi[0]));
  DqmomSolver relaxed;
  relaxed.compute(phi, xi, chi);
  EXPECT_EQ(relaxed.info(), DqmomStatus::solved);
  EXPECT_GT(relaxed.condition(), 1e13);
}

TEST(Dqmom, CloseNodesEitherMergeOrSolveAccuratelyAtEverySeparation) {
  // The default rule has no gap: for a pair, a triple or two pairs of nodes a distance
  // 1e-12..1 of the node range apart, the status is solved or merged (never singular, never
  // zero sources for the whole cell), and the sources satisfy Eq. 5.20 to 1e-12 relative to
  // the terms: the n-node equations when solved; the equations of the clusters (summed
  // sources at the weighted mean node, summed chi) when the pair merged.
  std::mt19937 random(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  DqmomSolver solver;
  for (int n : {3, 4, 6, 8})
    for (int layout = 0; layout < 3; ++layout)
      for (int decade = 0; decade <= 12; ++decade)
        for (int trial = 0; trial < 10; ++trial) {
          const double gap = std::pow(10.0, -decade) * (0.5 + 0.5 * unit(random));
          std::vector<double> phi(n), xi(n), chi(n);
          for (int a = 0; a < n; ++a) {
            xi[a] = 1.0 + a / (n - 1.0);
            phi[a] = 0.1 + unit(random);
            chi[a] = 1e-3 * (0.1 + unit(random)) * phi[a];
          }
          const int pair = n / 2;  // xi[pair] moves next to xi[pair - 1]
          xi[pair] = xi[pair - 1] + gap * (1.0 / (n - 1.0));
          if (layout == 1 && pair + 1 < n - 1) xi[pair + 1] = xi[pair] + gap * unit(random) / n;
          if (layout == 2 && pair > 1) xi[1] = xi[0] + gap * (0.5 + unit(random)) / n;
          solver.compute(phi, xi, chi);
          const std::string where = "n=" + std::to_string(n) + " layout " + std::to_string(layout) +
                                    " gap " + std::to_string(gap);
          ASSERT_TRUE(solver.info() == DqmomStatus::solved || solver.info() == DqmomStatus::merged)
              << where << ": " << to_string(solver.info());
          for (int a = 0; a < n; ++a) {
            ASSERT_TRUE(std::isfinite(solver.c_phi()[a])) << where;
            ASSERT_TRUE(std::isfinite(solver.c_xi()[a])) << where;
          }
          if (solver.info() == DqmomStatus::solved) {
            EXPECT_LT(eq520_residual(xi, chi, solver.c_phi(), solver.c_sigma()), 1e-12) << where;
          } else if (layout == 0 && solver.clusters() == n - 1) {
            std::vector<double> cluster_xi, cluster_chi;
            NodeVector cluster_phi(n - 1), cluster_sigma(n - 1);
            for (int a = 0, c = 0; a < n; ++a, ++c) {
              const bool merged_pair = a == pair - 1;
              const int b = merged_pair ? a + 1 : a;
              cluster_xi.push_back(
                  merged_pair ? (phi[a] * xi[a] + phi[b] * xi[b]) / (phi[a] + phi[b]) : xi[a]);
              cluster_chi.push_back(merged_pair ? chi[a] + chi[b] : chi[a]);
              cluster_phi[c] = solver.c_phi()[a] + (merged_pair ? solver.c_phi()[b] : 0.0);
              cluster_sigma[c] = solver.c_sigma()[a] + (merged_pair ? solver.c_sigma()[b] : 0.0);
              a = b;
            }
            EXPECT_LT(eq520_residual(cluster_xi, cluster_chi, cluster_phi, cluster_sigma), 1e-12)
                << where;
          }
          if (decade >= 7) {  // closer than merge_tolerance: always merged
            EXPECT_EQ(solver.info(), DqmomStatus::merged) << where;
          }
          if (decade <= 1 && layout == 0) {  // well separated: solved
            EXPECT_EQ(solver.info(), DqmomStatus::solved) << where;
          }
        }
}

TEST(Dqmom, WithoutAConditionLimitCloseNodesAreStillSolvedBackwardStably) {
  // min_rcond = 0: only merge_tolerance merges; the closed-form solve has an Eq. 5.20 residual
  // at rounding level for condition numbers up to ~1e40.
  DqmomSolver solver(1e-6, 0.0);
  for (double gap : {1e-2, 1e-4, 1e-5}) {
    const std::vector<double> phi = {0.2, 0.3, 0.3, 0.2}, xi = {1.0, 1.4, 1.4 + gap, 2.0};
    const std::vector<double> chi = {1e-4, 3e-4, 2e-4, 1e-4};
    solver.compute(phi, xi, chi);
    ASSERT_EQ(solver.info(), DqmomStatus::solved) << gap;
    EXPECT_LT(eq520_residual(xi, chi, solver.c_phi(), solver.c_sigma()), 1e-12) << gap;
  }
}

TEST(Dqmom, ZeroWeightGivesAZeroNodeSourceAndFiniteResults) {
  DqmomSolver solver;
  solver.compute(std::vector<double>{0.0, 1.0}, std::vector<double>{1.0, 2.0},
                 std::vector<double>{0.0, 1e-4});
  EXPECT_EQ(solver.info(), DqmomStatus::solved);
  EXPECT_EQ(solver.c_xi()[0], 0.0);
  for (int a = 0; a < 2; ++a) {
    EXPECT_TRUE(std::isfinite(solver.c_phi()[a]));
    EXPECT_TRUE(std::isfinite(solver.c_sigma()[a]));
  }
}

TEST(Dqmom, InvalidInputGivesZeroSourcesAndAStatus) {
  DqmomSolver solver;
  const std::vector<double> two = {0.5, 0.5};
  solver.compute(two, std::vector<double>{1.0, std::nan("")}, two);
  EXPECT_EQ(solver.info(), DqmomStatus::invalid_input);
  EXPECT_EQ(solver.size(), 2);
  EXPECT_EQ(solver.c_phi()[0], 0.0);
  solver.compute(two, std::vector<double>{1.0}, two);
  EXPECT_EQ(solver.info(), DqmomStatus::invalid_input);
  EXPECT_EQ(solver.size(), 0);
  solver.compute({}, {}, {});
  EXPECT_EQ(solver.info(), DqmomStatus::invalid_input);
  const std::vector<double> many(kMaxNodes + 1, 1.0);
  solver.compute(many, many, many);
  EXPECT_EQ(solver.info(), DqmomStatus::invalid_input);
  solver.compute(two, std::vector<double>{1.0, 2.0}, two, std::vector<double>{1.0});
  EXPECT_EQ(solver.info(), DqmomStatus::invalid_input);
}

TEST(Dqmom, ExtremeInputsNeverGiveNaNOrInf) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> log_value(-300, 300), unit(0, 1);
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 1 + trial % 8;
    std::vector<double> phi(n), xi(n), chi(n);
    for (int a = 0; a < n; ++a) {
      phi[a] = unit(random) < 0.2 ? 0.0 : std::pow(10.0, log_value(random) / 10);
      xi[a] = unit(random) < 0.2 && a > 0 ? xi[a - 1] : std::pow(10.0, log_value(random) / 30);
      chi[a] = std::pow(10.0, log_value(random));
    }
    DqmomSolver solver;
    solver.compute(phi, xi, chi);
    for (int a = 0; a < n; ++a) {
      ASSERT_TRUE(std::isfinite(solver.c_phi()[a]));
      ASSERT_TRUE(std::isfinite(solver.c_sigma()[a]));
      ASSERT_TRUE(std::isfinite(solver.c_xi()[a]));
    }
    ASSERT_FALSE(std::isnan(solver.condition()));
  }
}

TEST(Dqmom, ConstructorRejectsBadParametersAndNamesStatuses) {
  expect_input_error([] { DqmomSolver(-1.0); }, {"merge_tolerance = -1", "[0, 1)"});
  expect_input_error([] { DqmomSolver(1e-6, 2.0); }, {"min_rcond = 2"});
  expect_input_error([] { DqmomSolver(1e-6, 1e-14, -1.0); }, {"min_weight = -1"});
  EXPECT_STREQ(to_string(DqmomStatus::merged), "merged");
  EXPECT_STREQ(to_string(DqmomStatus::singular), "singular");
}

}  // namespace

namespace {

TEST(Dqmom, NegativeWeightIsInvalidInputWithAMessage) {
  DqmomSolver solver;
  const std::vector<double> phi = {0.5, -0.1, 0.6}, xi = {1e-3, 2e-3, 3e-3}, chi = {1e-9, 2e-9, 0};
  solver.compute(phi, xi, chi);
  EXPECT_EQ(solver.info(), DqmomStatus::invalid_input);
  EXPECT_NE(std::string(solver.message()).find("weights[1] = -0.1 is negative"), std::string::npos)
      << solver.message();
  ASSERT_EQ(solver.size(), 3);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(solver.c_phi()[a], 0.0);
}

TEST(Dqmom, LightNodeIsLeftOutAndTheOthersSolvedAsWithoutIt) {
  // A weight of 2e-300 (far below eps of M_0) took part in the solve, with a node speed
  // c^xi = w / phi that overflows once w > phi DBL_MAX, which zeroed every source of the cell
  // as singular (issue 11). Now its sources are zero and the other nodes get exactly the
  // sources of the solve without it.
  const std::vector<double> xi = {1e-3, 1.5e-3, 2e-3}, chi = {1e-9, 3e-9, 2e-9};
  const std::vector<double> phi = {0.4, 2e-300, 0.6};
  DqmomSolver solver, reference;
  solver.compute(phi, xi, chi);
  EXPECT_EQ(solver.info(), DqmomStatus::solved);
  EXPECT_EQ(solver.light_nodes(), 1);
  reference.compute(std::vector<double>{0.4, 0.6}, std::vector<double>{1e-3, 2e-3},
                    std::vector<double>{1e-9, 2e-9});
  ASSERT_EQ(reference.info(), DqmomStatus::solved);
  EXPECT_EQ(solver.c_phi()[1], 0.0);
  EXPECT_EQ(solver.c_sigma()[1], 0.0);
  EXPECT_EQ(solver.c_xi()[1], 0.0);
  for (int i = 0; i < 2; ++i) {
    const int a = i == 0 ? 0 : 2;
    EXPECT_EQ(solver.c_phi()[a], reference.c_phi()[i]);
    EXPECT_EQ(solver.c_sigma()[a], reference.c_sigma()[i]);
    EXPECT_EQ(solver.c_xi()[a], reference.c_xi()[i]);
  }
  EXPECT_NE(solver.c_phi()[0], 0.0);
  // min_relative_weight = 0 restores the old rule: the node takes part and moves at
  // c^xi = w / phi ~ 1e294 m/s (with a larger w it overflowed and the cell went singular).
  DqmomSolver all(1e-6, 1e-14, 1e-300, 0.0);
  all.compute(phi, xi, chi);
  EXPECT_EQ(all.light_nodes(), 0);
  EXPECT_GT(std::abs(all.c_xi()[1]), 1e280);
  expect_input_error([] { DqmomSolver(1e-6, 1e-14, 1e-300, 1.0); }, {"min_relative_weight = 1"});
}

}  // namespace

namespace {

/// Central difference quotient of the sources with respect to input j (a node for j < n, chi
/// of node j - n otherwise).
void source_quotient(const std::vector<double>& weights, const std::vector<double>& nodes,
                     const std::vector<double>& chi, int j, double step, std::vector<double>& dphi,
                     std::vector<double>& dsigma) {
  const int n = static_cast<int>(nodes.size());
  std::vector<double> xi_plus = nodes, xi_minus = nodes, chi_plus = chi, chi_minus = chi;
  (j < n ? xi_plus[j] : chi_plus[j - n]) += step;
  (j < n ? xi_minus[j] : chi_minus[j - n]) -= step;
  DqmomSolver plus, minus;
  plus.compute(weights, xi_plus, chi_plus);
  minus.compute(weights, xi_minus, chi_minus);
  for (int a = 0; a < n; ++a) {
    dphi[a] = (plus.c_phi()[a] - minus.c_phi()[a]) / (2 * step);
    dsigma[a] = (plus.c_sigma()[a] - minus.c_sigma()[a]) / (2 * step);
  }
}

}  // namespace

// The exact Jacobian's source part: Eq. 5.20 differentiated by the implicit function theorem
// against difference quotients of the solve, for n = 2..5 nodes of chute sizes.
TEST(Dqmom, DerivativesMatchDifferenceQuotientsOfTheSolve) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 4;
    std::vector<double> weights(n), nodes(n), chi(n);
    for (int a = 0; a < n; ++a) {
      weights[a] = 0.1 + u(rng);
      nodes[a] = 1e-3 * (0.5 + a + 0.6 * u(rng));  // separated: status solved
      chi[a] = 1e-7 * u(rng);
    }
    DqmomSolver solver;
    DqmomDerivatives exact;
    solver.derivatives(weights, nodes, chi, exact);
    ASSERT_EQ(solver.info(), DqmomStatus::solved);
    std::vector<double> dphi(n), dsigma(n);
    for (int j = 0; j < 2 * n; ++j) {
      const double scale = j < n ? 1e-3 : 1e-7;  // of the input
      source_quotient(weights, nodes, chi, j, 1e-6 * scale, dphi, dsigma);
      double largest = 0.0;
      for (int a = 0; a < n; ++a)
        largest = std::max({largest, std::abs(dphi[a]), std::abs(dsigma[a]) / 1e-3});
      for (int a = 0; a < n; ++a) {
        EXPECT_NEAR(exact.phi[a][j], dphi[a], 1e-6 * largest) << "n " << n << " j " << j;
        EXPECT_NEAR(exact.sigma[a][j], dsigma[a], 1e-6 * largest * 1e-3) << "n " << n << " j " << j;
      }
    }
  }
}

// Merged nodes: the sources stay linear in chi for the clusters found.
TEST(Dqmom, MergedDerivativesInChiAreTheSolveOfUnitChi) {
  const std::vector<double> weights{0.3, 0.3, 0.4}, nodes{1e-3, 1e-3 * (1 + 1e-9), 2e-3},
      chi{1e-7, 2e-7, 3e-7};
  DqmomSolver solver;
  DqmomDerivatives exact;
  solver.derivatives(weights, nodes, chi, exact);
  ASSERT_EQ(solver.info(), DqmomStatus::merged);
  std::vector<double> dphi(3), dsigma(3);
  for (int b = 0; b < 3; ++b) {
    source_quotient(weights, nodes, chi, 3 + b, 1e-9, dphi, dsigma);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(exact.phi[a][3 + b], dphi[a], 1e-6 * std::abs(dphi[a]) + 1e-3);
      EXPECT_NEAR(exact.sigma[a][3 + b], dsigma[a], 1e-6 * std::abs(dsigma[a]) + 1e-6);
    }
  }
  // derivatives() leaves the solver holding compute() of the real input.
  DqmomSolver plain;
  plain.compute(weights, nodes, chi);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(solver.c_phi()[a], plain.c_phi()[a]);
}
