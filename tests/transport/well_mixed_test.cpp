// A well-mixed start (the same nodes in every cell, weights varying) keeps the nodes uniform
// for any diffusivity: grad xi = 0 means chi = 0, no sources (thesis Eq. 5.23), and every
// flux of sigma_a is xi_a times that of phi_a. DQMOM then equals the class mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "helpers.hpp"

namespace polyseg::transport {
namespace {

const double kNodes[3] = {1.0e-3, 1.5e-3, 2.1e-3};

struct Case {
  std::string diffusivity;
  double parameter;
  std::string integrator;
  double tolerance;  // on max |xi - xi0| / xi0 and on |DQMOM - class| (per unit weight)
};

std::unique_ptr<TransportOperator> mixed_operator(const Case& c, bool sources) {
  testing::OperatorSpec spec;
  spec.nz = 40;
  spec.lz = 0.015;
  spec.nodes = 3;
  spec.scheme = "limited";
  spec.segregation = "marks";
  spec.segregation_parameters = {{"c", 6e4}};
  spec.diffusivity = c.diffusivity;
  if (c.diffusivity == "constant") spec.diffusivity_parameters = {{"D", c.parameter}};
  if (c.diffusivity == "shear") spec.diffusivity_parameters = {{"b", c.parameter}};
  spec.constants.inclination = 0.5236;
  spec.dqmom_sources = sources;
  return testing::make_operator(spec);
}

std::vector<double> mixed_state(const TransportOperator& op) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> weight(0.2, 1.0);
  std::vector<double> y(op.layout().state_size(op.grid().cells()));
  for (std::size_t c = 0; c < op.grid().cells(); ++c) {
    double w[3], total = 0.0;
    for (double& value : w) total += (value = weight(rng));
    for (int a = 0; a < 3; ++a) {
      testing::phi_of(y, op, c, a) = w[a] / total;
      testing::sigma_of(y, op, c, a) = w[a] / total * kNodes[a];
    }
  }
  return y;
}

void PrintTo(const Case& c, std::ostream* out) {
  *out << c.diffusivity << "(" << c.parameter << ") with " << c.integrator;
}

class WellMixed : public ::testing::TestWithParam<Case> {};

TEST_P(WellMixed, NodesStayUniformAndDqmomEqualsTheClassMode) {
  const Case c = GetParam();
  auto dqmom = mixed_operator(c, true);
  auto classes = mixed_operator(c, false);
  std::vector<double> shear;
  for (int j = 0; j < 40; ++j) shear.push_back(385.0 * std::sqrt(1.0 - (j + 0.5) / 40.0));
  const FlowFields flow{{}, {}, shear, {}};
  std::vector<double> y = mixed_state(*dqmom);
  std::vector<double> y_class = y;
  // At the start the sources are exactly zero in every cell (the fast path).
  std::vector<double> rate(y.size(), 0.0);
  dqmom->add_diffusion_and_sources(y, flow, rate);
  if (dqmom->has_diffusion()) {
    EXPECT_EQ(dqmom->last_source_stats().cells_skipped, 40);
    EXPECT_EQ(dqmom->last_source_stats().max_abs_c_phi, 0.0);
  }
  // Fixed steps: an adaptive controller would amplify round-off differences between the two
  // runs into different step sequences.
  const double advective = dqmom->max_stable_explicit_step(y, flow);
  const double diffusive = dqmom->max_stable_diffusion_step(y, flow);
  integrators::IntegratorSettings settings;
  settings.method = c.integrator;
  settings.relative_tolerance = 1e-9;
  settings.absolute_tolerance = 1e-14;
  settings.fixed_step =
      0.5 * (c.integrator == "ssp-rk3" ? std::min(advective, diffusive) : advective);
  testing::integrate(*dqmom, flow, y, 1.0, settings);
  testing::integrate(*classes, flow, y_class, 1.0, settings);
  // Structure: sigma_a = xi_a phi_a with the initial xi_a, in absolute terms (a node whose
  // weight has drained away is undefined; its sigma_a must still be xi_a times its weight).
  double structure = 0.0, difference = 0.0, moved = 0.0;
  const std::vector<double> start = mixed_state(*dqmom);
  for (std::size_t cell = 0; cell < 40; ++cell) {
    for (int a = 0; a < 3; ++a) {
      const double phi = testing::phi_of(y, *dqmom, cell, a);
      structure =
          std::max(structure, std::abs(testing::sigma_of(y, *dqmom, cell, a) / kNodes[a] - phi));
      difference =
          std::max(difference, std::abs(phi - testing::phi_of(y_class, *classes, cell, a)));
      moved = std::max(moved, std::abs(phi - testing::phi_of(start, *dqmom, cell, a)));
    }
  }
  std::cout << "[ measured ] " << c.diffusivity << " " << c.parameter << " with " << c.integrator
            << ": |sigma/xi0 - phi| " << structure << ", |DQMOM - class| " << difference
            << ", weights moved by " << moved << '\n';
  EXPECT_GT(moved, 0.05) << "the weights must have segregated for the test to mean anything";
  EXPECT_LE(structure, c.tolerance);
  EXPECT_LE(difference, c.tolerance);
}

// Explicit integration keeps the structure sigma_a = xi_a phi_a to round-off; the Newton
// iteration of the implicit methods (difference-quotient Jacobian) breaks it at the level of
// its convergence tolerance.
INSTANTIATE_TEST_SUITE_P(Diffusivities, WellMixed,
                         ::testing::Values(Case{"none", 0.0, "ssp-rk3", 1e-14},
                                           Case{"constant", 1e-6, "ssp-rk3", 1e-14},
                                           Case{"constant", 1.2e-5, "ssp-rk3", 1e-14},
                                           Case{"shear", 0.05, "ssp-rk3", 1e-14},
                                           Case{"constant", 1.2e-5, "fixed-imex", 1e-9},
                                           Case{"shear", 0.05, "imex-euler", 1e-9}),
                         [](const auto& info) {
                           std::string name = info.param.diffusivity + "_" +
                                              std::to_string(info.index) + "_" +
                                              info.param.integrator;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace polyseg::transport
