// Sharp fronts: under the operator's own step bound, forward Euler and SSP-RK3 keep every
// weight non-negative and every node inside the range its node started in, for both
// schemes. The start is segregated upside down (large under small) with empty nodes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "helpers.hpp"

namespace polyseg::transport {
namespace {

using testing::OperatorSpec;

struct Front {
  std::unique_ptr<TransportOperator> op;
  std::vector<double> y, shear, w;
  double lo[2], hi[2];
};

Front inverted_front(const std::string& scheme) {
  OperatorSpec spec;
  spec.nz = 60;
  spec.lz = 0.015;
  spec.scheme = scheme;
  spec.segregation = "marks";
  spec.segregation_parameters = {{"c", 6e4}};
  spec.constants.inclination = 0.5236;
  Front front;
  front.op = testing::make_operator(spec);
  const auto& op = *front.op;
  front.y.assign(op.layout().state_size(op.grid().cells()), 0.0);
  front.lo[0] = 1.0e-3, front.hi[0] = 1.2e-3;  // small node
  front.lo[1] = 1.8e-3, front.hi[1] = 2.0e-3;  // large node
  for (int j = 0; j < spec.nz; ++j) {
    const double z = op.grid().z_centre(j) / spec.lz;
    const int present = z < 0.5 ? 1 : 0;  // large below, small above
    const double xi = front.lo[present] + (front.hi[present] - front.lo[present]) * z;
    testing::phi_of(front.y, op, j, present) = 1.0;
    testing::sigma_of(front.y, op, j, present) = xi;
    front.shear.push_back(385.0 * std::sqrt(1.0 - z));
    front.w.push_back(0.02 * std::sin(9.0 * z));  // a bulk motion across the front as well
  }
  return front;
}

void expect_positive_and_bounded(const Front& front, const std::vector<double>& y,
                                 const std::string& label) {
  const auto& op = *front.op;
  for (std::size_t c = 0; c < op.grid().cells(); ++c) {
    for (int a = 0; a < 2; ++a) {
      const double phi = y[c * 4 + a];
      ASSERT_GE(phi, -1e-15) << label << " cell " << c << " node " << a;
      if (phi > 1e-10) {
        const double xi = y[c * 4 + 2 + a] / phi;
        ASSERT_GE(xi, front.lo[a] * (1 - 1e-12)) << label << " cell " << c << " node " << a;
        ASSERT_LE(xi, front.hi[a] * (1 + 1e-12)) << label << " cell " << c << " node " << a;
      }
    }
  }
}

class SharpFront : public ::testing::TestWithParam<std::string> {};

TEST_P(SharpFront, ForwardEulerAtTheStepBoundKeepsWeightsPositiveAndNodesBounded) {
  Front front = inverted_front(GetParam());
  const FlowFields flow{{}, front.w, front.shear, {}};
  std::vector<double> rate(front.y.size());
  double t = 0.0;
  for (int step = 0; step < 400; ++step) {
    const double dt = front.op->max_stable_explicit_step(front.y, flow);
    ASSERT_TRUE(std::isfinite(dt) && dt > 0.0);
    std::fill(rate.begin(), rate.end(), 0.0);
    front.op->add_advection(front.y, flow, rate);
    for (std::size_t i = 0; i < rate.size(); ++i) front.y[i] += dt * rate[i];
    t += dt;
    expect_positive_and_bounded(front, front.y, GetParam() + " step " + std::to_string(step));
  }
  // The front moved: small particles reached the lower half.
  double small_below = 0.0;
  for (int j = 0; j < 30; ++j) small_below += front.y[j * 4 + 0];
  EXPECT_GT(small_below, 0.5) << "t = " << t;
}

TEST_P(SharpFront, SspRk3AtTheInitialStepBoundKeepsWeightsPositiveAndNodesBounded) {
  Front front = inverted_front(GetParam());
  const FlowFields flow{{}, front.w, front.shear, {}};
  integrators::IntegratorSettings settings;
  settings.method = "ssp-rk3";
  // The bound moves with the composition; half of the initial bound stays below it here.
  settings.fixed_step = 0.5 * front.op->max_stable_explicit_step(front.y, flow);
  auto integrator = integrators::make_integrator(settings, testing::ode_system(*front.op, flow));
  integrator->reset(0.0, front.y);
  for (int k = 1; k <= 40; ++k) {
    integrator->advance(k * 10 * settings.fixed_step, front.y);
    expect_positive_and_bounded(front, front.y, GetParam() + " output " + std::to_string(k));
  }
}

INSTANTIATE_TEST_SUITE_P(Schemes, SharpFront,
                         ::testing::Values("upwind", "limited", "limited-minmod"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace polyseg::transport
