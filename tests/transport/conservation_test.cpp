// Closed column (no flux through base and surface, x periodic): total M0 and M1 are conserved
// to round-off by every part of the operator, including the DQMOM sources; the drift of M2
// and M3 (not conserved by n-node DQMOM on a grid) is measured.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "helpers.hpp"

namespace polyseg::transport {
namespace {

using testing::OperatorSpec;

OperatorSpec chute(int nx, int nz, const std::string& scheme) {
  OperatorSpec spec;
  spec.nx = nx;
  spec.nz = nz;
  spec.lx = 0.01;
  spec.lz = 0.015;
  spec.scheme = scheme;
  spec.segregation = "marks";
  spec.segregation_parameters = {{"c", 6e4}};
  spec.diffusivity = "constant";
  spec.diffusivity_parameters = {{"D", 1.2e-5}};
  spec.constants.inclination = 0.5236;
  return spec;
}

/// Weights random with M0 = 1; node a random within +-10% of (1 + a) mm.
std::vector<double> random_separated_state(const TransportOperator& op, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> weight(0.1, 1.0), jitter(0.9, 1.1);
  std::vector<double> y(op.layout().state_size(op.grid().cells()), 0.0);
  for (std::size_t c = 0; c < op.grid().cells(); ++c) {
    double total = 0.0;
    std::vector<double> w(op.nodes());
    for (auto& value : w) total += (value = weight(rng));
    for (int a = 0; a < op.nodes(); ++a) {
      testing::phi_of(y, op, c, a) = w[a] / total;
      testing::sigma_of(y, op, c, a) = w[a] / total * (1.0 + a) * 1e-3 * jitter(rng);
    }
  }
  return y;
}

struct Flow {
  std::vector<double> u, w, shear;
  FlowFields fields() const { return {u, w, shear, {}}; }
};

Flow chute_flow(const Grid& grid) {
  Flow flow;
  for (int ix = 0; ix < grid.nx(); ++ix) {
    for (int j = 0; j < grid.nz(); ++j) {
      const double z = grid.z_centre(j) / grid.lz();
      flow.u.push_back(1.5 * z * (2.0 - z));
      flow.w.push_back(grid.nx() > 1 ? 0.02 * std::sin(3.14159 * z) * std::cos(1.7 * ix) : 0.0);
      flow.shear.push_back(385.0 * std::sqrt(1.0 - z));
    }
  }
  return flow;
}

void expect_conserved(const std::vector<double>& before, const std::vector<double>& after,
                      const std::string& label) {
  EXPECT_NEAR(after[0], before[0], 1e-12 * std::abs(before[0])) << label << ": M0";
  EXPECT_NEAR(after[1], before[1], 1e-12 * std::abs(before[1])) << label << ": M1";
  const double drift2 = (after[2] - before[2]) / before[2];
  const double drift3 = (after[3] - before[3]) / before[3];
  std::cout << "[ measured ] " << label << ": relative drift M2 " << drift2 << ", M3 " << drift3
            << '\n';
  // Measured 0.04-0.3 % (M2) and 0.1-0.9 % (M3) for these runs; bounded at ~3x that.
  EXPECT_LT(std::abs(drift2), 0.01) << label;
  EXPECT_LT(std::abs(drift3), 0.03) << label;
}

class ClosedColumn : public ::testing::TestWithParam<std::string> {};

TEST_P(ClosedColumn, SingleColumnConservesM0AndM1ToRoundOff) {
  auto op = testing::make_operator(chute(1, 30, GetParam()));
  const Flow flow = chute_flow(op->grid());
  std::vector<double> y = random_separated_state(*op, 17);
  const auto before = testing::total_moments(*op, y, 4);
  integrators::IntegratorSettings settings;
  settings.method = "imex";
  settings.relative_tolerance = 1e-6;
  settings.absolute_tolerance = 1e-12;
  testing::integrate(*op, flow.fields(), y, 0.2, settings);
  const SourceStats stats = op->last_source_stats();
  EXPECT_GT(stats.cells_solved + stats.cells_merged, 0) << "sources must be active";
  expect_conserved(before, testing::total_moments(*op, y, 4), "nx = 1, " + GetParam());
}

TEST_P(ClosedColumn, TwoDimensionalGridConservesM0AndM1ToRoundOff) {
  auto op = testing::make_operator(chute(4, 12, GetParam()));
  const Flow flow = chute_flow(op->grid());
  std::vector<double> y = random_separated_state(*op, 23);
  const auto before = testing::total_moments(*op, y, 4);
  integrators::IntegratorSettings settings;
  settings.method = "explicit";
  settings.relative_tolerance = 1e-6;
  settings.absolute_tolerance = 1e-12;
  testing::integrate(*op, flow.fields(), y, 0.05, settings);
  expect_conserved(before, testing::total_moments(*op, y, 4), "nx = 4, " + GetParam());
}

TEST_P(ClosedColumn, EachPartOfTheRateMovesNoTotalVolumeOrM1) {
  auto op = testing::make_operator(chute(3, 9, GetParam()));
  const Flow flow = chute_flow(op->grid());
  const std::vector<double> y = random_separated_state(*op, 5);
  for (int part = 0; part < 2; ++part) {
    std::vector<double> rate(y.size(), 0.0);
    if (part == 0) op->add_advection(y, flow.fields(), rate);
    if (part == 1) op->add_diffusion_and_sources(y, flow.fields(), rate);
    double m0 = 0.0, m1 = 0.0, scale0 = 0.0, scale1 = 0.0;
    for (std::size_t c = 0; c < op->grid().cells(); ++c) {
      for (int a = 0; a < 2; ++a) {
        m0 += testing::phi_of(rate, *op, c, a);
        m1 += testing::sigma_of(rate, *op, c, a);
        scale0 += std::abs(testing::phi_of(rate, *op, c, a));
        scale1 += std::abs(testing::sigma_of(rate, *op, c, a));
      }
    }
    EXPECT_LE(std::abs(m0), 1e-13 * scale0) << "part " << part;
    EXPECT_LE(std::abs(m1), 1e-13 * scale1) << "part " << part;
    EXPECT_GT(scale0, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Schemes, ClosedColumn, ::testing::Values("upwind", "limited"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace polyseg::transport
