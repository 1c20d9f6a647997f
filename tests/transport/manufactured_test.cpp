// Manufactured solutions on a 2D grid with both velocity components: the advection schemes
// converge with order ~1 (upwind) and ~2 (limited), the diffusion operator with order 2.
//
// Exact fields on [0, L] x [0, H], x periodic, no flux at z = 0, H:
//   phi   = 1 + 0.3 cos(pi z/H) sin(2 pi (x - U0 t)/L)
//   xi    = 1.5 + 0.4 cos(pi z/H) cos(2 pi x/L) (sigma = phi xi)
//   u     = U0 (1 + 0.5 cos(pi z/H)),  w = W0 sin(pi z/H) cos(2 pi x/L)
// w vanishes at the walls and d/dz of phi and sigma vanishes there, so the exact wall flux is
// zero as the operator imposes. The test adds the residual of each equation (computed with
// exact derivatives) as a source; class mode (fixed nodes, no DQMOM sources).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "helpers.hpp"
#include "jet.hpp"

namespace polyseg::transport {
namespace {

using testing::Jet;

constexpr double kL = 1.0, kH = 0.5, kU = 1.0, kW = 0.3, kD = 2e-3;
constexpr double kPi = std::numbers::pi;

struct Fields {
  Jet phi, sigma, u, w;
};

Fields exact(double x, double z, double t) {
  const Jet X = Jet::variable_x(x), Z = Jet::variable_z(z), T = Jet::variable_t(t);
  const Jet cz = cos((kPi / kH) * Z);
  const Jet phi = 1.0 + 0.3 * (cz * sin((2 * kPi / kL) * (X - kU * T)));
  const Jet xi = 1.5 + 0.4 * (cz * cos((2 * kPi / kL) * X));
  const Jet u = kU * (1.0 + 0.5 * cz);
  const Jet w = kW * (sin((kPi / kH) * Z) * cos((2 * kPi / kL) * X));
  return {phi, phi * xi, u, w};
}

struct Errors {
  double phi_error = 0.0;  // mean |error| over cells
  double sigma_error = 0.0;
};

Errors run(const std::string& scheme, int nx, bool with_diffusion) {
  testing::OperatorSpec spec;
  spec.nx = nx;
  spec.nz = nx / 2;
  spec.lx = kL;
  spec.lz = kH;
  spec.nodes = 1;
  spec.scheme = scheme;
  spec.dqmom_sources = false;
  if (with_diffusion) {
    spec.diffusivity = "constant";
    spec.diffusivity_parameters = {{"D", kD}};
  }
  auto op = testing::make_operator(spec);
  const Grid& grid = op->grid();
  std::vector<double> u, w, y(2 * grid.cells());
  for (int ix = 0; ix < grid.nx(); ++ix) {
    for (int j = 0; j < grid.nz(); ++j) {
      const Fields f = exact(grid.x_centre(ix), grid.z_centre(j), 0.0);
      u.push_back(f.u.v);
      w.push_back(f.w.v);
      y[2 * grid.index(ix, j)] = f.phi.v;
      y[2 * grid.index(ix, j) + 1] = f.sigma.v;
    }
  }
  const FlowFields flow{u, w, {}, {}};
  const double d = with_diffusion ? kD : 0.0;
  const integrators::Rhs source = [&grid, d](double t, std::span<const double>,
                                             std::span<double> rate) {
    for (int ix = 0; ix < grid.nx(); ++ix) {
      for (int j = 0; j < grid.nz(); ++j) {
        const Fields f = exact(grid.x_centre(ix), grid.z_centre(j), t);
        rate[2 * grid.index(ix, j)] = testing::transport_source(f.phi, f.u, f.w, d);
        rate[2 * grid.index(ix, j) + 1] = testing::transport_source(f.sigma, f.u, f.w, d);
      }
    }
  };
  integrators::OdeSystem system = testing::ode_system(*op, flow, source);
  // Everything explicit (SSP-RK3): the time error (dt^3 ~ h^3) stays below the space error.
  integrators::OdeSystem all_explicit;
  all_explicit.size = system.size;
  all_explicit.explicit_part = [system](double t, std::span<const double> y,
                                        std::span<double> rate) {
    system.explicit_part(t, y, rate);
    if (system.implicit_part) {
      std::vector<double> more(rate.size());
      system.implicit_part(t, y, more);
      for (std::size_t i = 0; i < rate.size(); ++i) rate[i] += more[i];
    }
  };
  integrators::IntegratorSettings settings;
  settings.method = "ssp-rk3";
  settings.fixed_step = 0.2 * grid.dx() / (1.5 * kU);
  auto integrator = integrators::make_integrator(settings, all_explicit);
  integrator->reset(0.0, y);
  const double t_end = 0.3;
  integrator->advance(t_end, y);
  Errors result;
  for (int ix = 0; ix < grid.nx(); ++ix) {
    for (int j = 0; j < grid.nz(); ++j) {
      const Fields f = exact(grid.x_centre(ix), grid.z_centre(j), t_end);
      result.phi_error += std::abs(y[2 * grid.index(ix, j)] - f.phi.v);
      result.sigma_error += std::abs(y[2 * grid.index(ix, j) + 1] - f.sigma.v);
    }
  }
  result.phi_error /= grid.cells();
  result.sigma_error /= grid.cells();
  return result;
}

struct Expectation {
  std::string scheme;
  double low, high;
};

class Manufactured : public ::testing::TestWithParam<Expectation> {};

TEST_P(Manufactured, AdvectionDiffusionConvergesWithTheSchemesOrder) {
  const Expectation e = GetParam();
  const Errors coarse = run(e.scheme, 32, true);
  const Errors medium = run(e.scheme, 64, true);
  const Errors fine = run(e.scheme, 128, true);
  const double order_phi = std::log2(medium.phi_error / fine.phi_error);
  const double order_sigma = std::log2(medium.sigma_error / fine.sigma_error);
  std::cout << "[ measured ] " << e.scheme << " L1 errors phi " << coarse.phi_error << " "
            << medium.phi_error << " " << fine.phi_error << " (orders "
            << std::log2(coarse.phi_error / medium.phi_error) << ", " << order_phi
            << "); sigma orders " << std::log2(coarse.sigma_error / medium.sigma_error) << ", "
            << order_sigma << '\n';
  EXPECT_GT(order_phi, e.low);
  EXPECT_LT(order_phi, e.high);
  EXPECT_GT(order_sigma, e.low);
  EXPECT_LT(order_sigma, e.high);
}

INSTANTIATE_TEST_SUITE_P(Schemes, Manufactured,
                         ::testing::Values(Expectation{"upwind", 0.85, 1.2},
                                           Expectation{"limited", 1.75, 2.5},
                                           Expectation{"limited-minmod", 1.7, 2.3}),
                         [](const auto& info) {
                           std::string name = info.param.scheme;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(ManufacturedDiffusion, DiffusionOperatorIsSecondOrderInTheMaxNorm) {
  // Apply the diffusion operator to the exact fields; compare with D (q_xx + q_zz).
  double previous = 0.0;
  for (int nx : {16, 32, 64, 128}) {
    testing::OperatorSpec spec;
    spec.nx = nx;
    spec.nz = nx / 2;
    spec.lx = kL;
    spec.lz = kH;
    spec.nodes = 1;
    spec.dqmom_sources = false;
    spec.diffusivity = "constant";
    spec.diffusivity_parameters = {{"D", kD}};
    auto op = testing::make_operator(spec);
    const Grid& grid = op->grid();
    std::vector<double> y(2 * grid.cells()), rate(y.size(), 0.0);
    for (int ix = 0; ix < nx; ++ix)
      for (int j = 0; j < grid.nz(); ++j) {
        const Fields f = exact(grid.x_centre(ix), grid.z_centre(j), 0.1);
        y[2 * grid.index(ix, j)] = f.phi.v;
        y[2 * grid.index(ix, j) + 1] = f.sigma.v;
      }
    op->add_diffusion_and_sources(y, {}, rate);
    double error = 0.0;
    for (int ix = 0; ix < nx; ++ix)
      for (int j = 0; j < grid.nz(); ++j) {
        const Fields f = exact(grid.x_centre(ix), grid.z_centre(j), 0.1);
        error = std::max(error, std::abs(rate[2 * grid.index(ix, j)] - kD * (f.phi.xx + f.phi.zz)));
        error = std::max(
            error, std::abs(rate[2 * grid.index(ix, j) + 1] - kD * (f.sigma.xx + f.sigma.zz)));
      }
    if (previous > 0.0) {
      const double order = std::log2(previous / error);
      std::cout << "[ measured ] diffusion nx = " << nx << ": max error " << error << ", order "
                << order << '\n';
      EXPECT_NEAR(order, 2.0, 0.15);
    }
    previous = error;
  }
}

}  // namespace
}  // namespace polyseg::transport
