// Advection scheme "limited-minmod": MUSCL with the minmod limiter (the most diffusive TVD
// second-order limiter); same step bounds as "limited".
#include <algorithm>
#include <cmath>

#include "plugins.hpp"

namespace polyseg::transport::detail {

namespace {

class Minmod final : public AdvectionScheme {
 public:
  const SchemeInfo& info() const override {
    static const SchemeInfo info{"limited-minmod", "MUSCL, minmod limiter (second order)", 2, 0.25,
                                 2};
    return info;
  }
  double slope(double backward, double forward) const override {
    if (backward * forward <= 0.0) return 0.0;
    return std::copysign(std::min(std::abs(backward), std::abs(forward)), backward);
  }
  void slope_derivatives(double backward, double forward, double& d_backward,
                         double& d_forward) const override {
    d_backward = d_forward = 0.0;
    if (backward * forward <= 0.0) return;
    (std::abs(forward) < std::abs(backward) ? d_forward : d_backward) = 1.0;
  }
};

}  // namespace

std::unique_ptr<AdvectionScheme> make_minmod_scheme() {
  return std::make_unique<Minmod>();
}

}  // namespace polyseg::transport::detail
