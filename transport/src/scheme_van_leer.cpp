// Advection scheme "limited": MUSCL with van Leer's limiter, s = 2 a b / (a + b) when the
// backward and forward differences a, b have the same sign, else 0. Second order away from
// extrema; forward-Euler positivity for CFL <= 1/2, node bounds for CFL <= 1/4.
#include "plugins.hpp"

namespace polyseg::transport::detail {

namespace {

class VanLeer final : public AdvectionScheme {
 public:
  const SchemeInfo& info() const override {
    static const SchemeInfo info{"limited", "MUSCL, van Leer limiter (second order)", 2, 0.25, 2};
    return info;
  }
  double slope(double backward, double forward) const override {
    const double product = backward * forward;
    return product > 0.0 ? 2.0 * product / (backward + forward) : 0.0;
  }
  void slope_derivatives(double backward, double forward, double& d_backward,
                         double& d_forward) const override {
    d_backward = d_forward = 0.0;
    if (!(backward * forward > 0.0)) return;
    const double sum = backward + forward;
    d_backward = 2.0 * forward * forward / (sum * sum);
    d_forward = 2.0 * backward * backward / (sum * sum);
  }
};

}  // namespace

std::unique_ptr<AdvectionScheme> make_van_leer_scheme() {
  return std::make_unique<VanLeer>();
}

}  // namespace polyseg::transport::detail
