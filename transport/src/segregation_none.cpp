// Segregation velocity "none": v_s,a = 0 (pure advection-diffusion of the classes/nodes).
#include <algorithm>

#include "plugins.hpp"

namespace polyseg::transport::detail {

namespace {

class NoSegregation final : public DifferentiableSegregation<NoSegregation> {
 public:
  const ClosureInfo& info() const override { return no_segregation_info(); }
  template <class T>
  void velocities(const BasicLocalState<T>& state, T* velocity_x, T* velocity_z) const {
    std::fill(velocity_x, velocity_x + state.nodes, T(0.0));
    std::fill(velocity_z, velocity_z + state.nodes, T(0.0));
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
