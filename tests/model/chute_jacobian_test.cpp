// The chute model's exact Jacobian (chute_jacobian.cpp) against central difference quotients of
// its right-hand sides on states of a run from rest (the transient mu(I) flow accelerating,
// the nodes segregating): the transport, the momentum rows and their coupling through the
// shear rates and M1/M0. And the run it drives: the same layers as the difference-quotient path
// within the integrator tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "polyseg/model/chute_model.hpp"
#include "polyseg/model/scene_reader.hpp"

namespace polyseg::model {
namespace {

const std::filesystem::path kCases = POLYSEG_CASES_DIR;

/// The state of `scene` after t seconds from rest.
std::vector<double> state_at(const Scene& scene, double t) {
  ChuteModel model(scene);
  auto integrator = integrators::make_integrator(model.integrator_settings(), model.ode_system());
  std::vector<double> y = model.initial_state();
  integrator->reset(0.0, y);
  integrator->advance(t, y);
  return y;
}

/// Dense matrix collected from a JacobianMatrix over a band as wide as the state.
struct Dense {
  std::size_t n;
  std::vector<double> band;  // column-major, stride 2n - 1, diagonal at n - 1
  explicit Dense(std::size_t size) : n(size), band(size * (2 * size - 1), 0.0) {}
  integrators::JacobianMatrix view() { return {band.data(), n, 2 * n - 1, n - 1, n - 1, n - 1}; }
  double operator()(std::size_t i, std::size_t j) const {
    return band[j * (2 * n - 1) + n - 1 + i - j];
  }
};

/// At the state after t seconds, each weight and weighted node moved by a random 0.1 %: a
/// well-mixed bed stays uniform to round-off in its interior, where a limiter's branch
/// follows the sign of round-off and no difference quotient can resolve it.
void expect_exact_jacobian(const Scene& scene, double t, bool all_terms) {
  const double step = 1e-6;
  ChuteModel model(scene);
  ASSERT_EQ(model.jacobian_name(), "exact") << model.exact_jacobian_unavailable();
  std::vector<double> y0 = state_at(scene, t);
  const std::size_t n = y0.size();
  const std::size_t cell_stride = n / static_cast<std::size_t>(model.cells());
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> jitter(0.999, 1.001);
  for (std::size_t j = 0; j < n; ++j)
    if (j % cell_stride < 2 * static_cast<std::size_t>(model.nodes())) y0[j] *= jitter(rng);
  Dense exact(n);
  integrators::JacobianMatrix view = exact.view();
  model.jacobian(y0, all_terms, view);
  integrators::OdeSystem system = model.ode_system();
  const integrators::Rhs& f = all_terms ? system.combined_part : system.implicit_part;
  // Scales of the unknowns: weights ~1, weighted nodes ~1 mm, velocities ~1 m/s.
  const std::size_t stride = n / static_cast<std::size_t>(model.cells());
  const auto scale = [&](std::size_t j) {
    const std::size_t k = j % stride;
    if (k < static_cast<std::size_t>(model.nodes())) return 1.0;
    return k < 2 * static_cast<std::size_t>(model.nodes()) ? 1e-3 : 1.0;
  };
  std::vector<double> y = y0, plus(n), minus(n);
  std::vector<double> quotient(n * n);
  for (std::size_t j = 0; j < n; ++j) {
    const double h = step * std::min(scale(j), std::max(std::abs(y0[j]), 1e-6 * scale(j)));
    y[j] = y0[j] + h;
    f(t, y, plus);
    y[j] = y0[j] - h;
    f(t, y, minus);
    y[j] = y0[j];
    for (std::size_t i = 0; i < n; ++i) quotient[i * n + j] = (plus[i] - minus[i]) / (2 * h);
  }
  int checked = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double row_scale = 0.0;
    for (std::size_t j = 0; j < n; ++j)
      row_scale = std::max(row_scale, std::abs(quotient[i * n + j]) * scale(j));
    for (std::size_t j = 0; j < n; ++j) {
      EXPECT_NEAR(exact(i, j) * scale(j), quotient[i * n + j] * scale(j), 1e-5 * row_scale + 1e-300)
          << scene.file << " n = " << scene.psd.nodes << " " << scene.numerics.scheme
          << " t = " << t << " row " << i << " column " << j
          << (all_terms ? " (all terms)" : " (implicit terms)");
      checked += exact(i, j) != 0.0;
    }
  }
  EXPECT_GT(checked, static_cast<int>(3 * n));  // the Jacobian is not empty
}

Scene small(const std::string& file, std::vector<std::string> overrides = {}) {
  overrides.push_back("geometry.cells_z=12");
  return load_scene(kCases / file, overrides);
}

TEST(ChuteJacobian, DefaultSceneFromRestMatchesDifferenceQuotients) {
  for (double t : {0.05, 0.6}) {
    expect_exact_jacobian(small("periodic_chute.toml"), t, true);
    expect_exact_jacobian(small("periodic_chute.toml"), t, false);
  }
}

TEST(ChuteJacobian, NodesSchemesAndClosuresMatchDifferenceQuotients) {
  expect_exact_jacobian(
      small("periodic_chute.toml", {"psd.nodes=3", "numerics.scheme=\"limited\""}), 0.6, true);
  expect_exact_jacobian(small("periodic_chute.toml", {"psd.nodes=4"}), 0.6, true);
  // The DEM-selected closures: percolation segregation, shear-rate diffusivity.
  expect_exact_jacobian(small("dem/selection/fitted_scene.toml"), 0.6, true);
  // The fully developed flow: the shear rate follows the local M1/M0 (Eq. 2.23).
  expect_exact_jacobian(small("dem/selection/fitted_scene.toml", {"flow.type=\"fully_developed\""}),
                        0.6, true);
  expect_exact_jacobian(small("periodic_chute.toml", {"flow.type=\"fully_developed\""}), 0.6,
                        false);
}

TEST(ChuteJacobian, SaysWhyAScenesHasNone) {
  Scene scene = small("periodic_chute.toml", {"psd.nodes=5"});
  ChuteModel five(scene);
  EXPECT_EQ(five.jacobian_name(), "difference quotients");
  EXPECT_NE(five.exact_jacobian_unavailable().find("up to 4 nodes"), std::string::npos)
      << five.exact_jacobian_unavailable();
  EXPECT_FALSE(static_cast<bool>(five.ode_system().jacobian));
  Scene quotients = small("periodic_chute.toml", {"numerics.jacobian=\"difference_quotient\""});
  EXPECT_EQ(ChuteModel(quotients).jacobian_name(), "difference quotients");
}

// The exact and the difference-quotient Newton matrices drive the same solution, with the
// scene's BDF and with the ESDIRK path it replaced: after 8 s every cell's M1/M0 lies within
// the integrator's tolerance of a reference run at rtol 1e-9.
TEST(ChuteJacobian, RunsEqualTheDifferenceQuotientRunsWithinTolerance) {
  const auto mean_diameters = [](const std::vector<std::string>& overrides) {
    const Scene scene = load_scene(kCases / "periodic_chute.toml", overrides);
    ChuteModel model(scene);
    CellFields fields;
    model.fields(state_at(scene, 8.0), fields);
    return fields.mean_diameter;
  };
  const std::vector<double> reference =
      mean_diameters({"numerics.integrator=\"implicit\"", "numerics.relative_tolerance=1e-9",
                      "numerics.absolute_tolerance=1e-13"});
  const std::vector<std::vector<std::string>> settings = {
      {},
      {"numerics.jacobian=\"difference_quotient\""},
      {"numerics.integrator=\"implicit\""},
      {"numerics.integrator=\"implicit\"", "numerics.jacobian=\"difference_quotient\""}};
  for (const auto& overrides : settings) {
    const std::vector<double> d = mean_diameters(overrides);
    double worst = 0.0;
    for (std::size_t c = 0; c < d.size(); ++c)
      worst = std::max(worst, std::abs(d[c] - reference[c]) / reference[c]);
    std::string label;
    for (const std::string& o : overrides) label += o + " ";
    // Within rtol = 1e-5 (measured: 1e-6 for the BDF, 2e-8 for the ESDIRK).
    EXPECT_LT(worst, 1e-5) << (label.empty() ? "the scene as shipped" : label);
    EXPECT_GT(worst, 0.0) << "a different integration is not bit-identical to the reference";
  }
}

}  // namespace
}  // namespace polyseg::model
