// Segregation velocity "none": v_s,a = 0 (pure advection-diffusion of the classes/nodes).
#include <algorithm>

#include "plugins.hpp"

namespace polyseg::transport::detail {

namespace {

class NoSegregation final : public SegregationVelocity {
 public:
  const ClosureInfo& info() const override { return no_segregation_info(); }
  void compute(const LocalState&, std::span<double> velocity_x,
               std::span<double> velocity_z) const override {
    std::fill(velocity_x.begin(), velocity_x.end(), 0.0);
    std::fill(velocity_z.begin(), velocity_z.end(), 0.0);
  }
  bool identically_zero() const override { return true; }
};

}  // namespace

const ClosureInfo& no_segregation_info() {
  static const ClosureInfo info{"none", "no segregation: v_s,a = 0", {}};
  return info;
}

std::unique_ptr<SegregationVelocity> make_no_segregation(const ClosureParameters&) {
  return std::make_unique<NoSegregation>();
}

}  // namespace polyseg::transport::detail
