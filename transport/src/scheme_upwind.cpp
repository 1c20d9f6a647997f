// Advection scheme "upwind": first order, face value = upwind cell value (the thesis's
// scheme). Forward Euler keeps phi >= 0 and nodes bounded for CFL <= 1.
#include "plugins.hpp"

namespace polyseg::transport::detail {

namespace {

class Upwind final : public AdvectionScheme {
 public:
  const SchemeInfo& info() const override {
    static const SchemeInfo info{"upwind", "first-order upwind (thesis)", 1, 1.0, 1};
    return info;
  }
  double slope(double, double) const override { return 0.0; }
  void slope_derivatives(double, double, double& d_backward, double& d_forward) const override {
    d_backward = d_forward = 0.0;
  }
};

}  // namespace

std::unique_ptr<AdvectionScheme> make_upwind_scheme() {
  return std::make_unique<Upwind>();
}

}  // namespace polyseg::transport::detail
