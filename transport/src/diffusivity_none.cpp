// Diffusivity "none": D = 0. The operator then skips diffusion and DQMOM sources entirely.
#include "plugins.hpp"

namespace polyseg::transport::detail {

namespace {

class NoDiffusivity final : public DifferentiableDiffusivity<NoDiffusivity> {
 public:
  const ClosureInfo& info() const override { return no_diffusivity_info(); }
  template <class T>
  T diffusivity(const BasicLocalState<T>&) const {
    return T(0.0);
  }
  bool identically_zero() const override { return true; }
  bool depends_on_shear_rate() const override { return false; }
};

}  // namespace

const ClosureInfo& no_diffusivity_info() {
  static const ClosureInfo info{"none", "no diffusion (D = 0): no remixing, no DQMOM sources", {}};
  return info;
}

std::unique_ptr<Diffusivity> make_no_diffusivity(const ClosureParameters&) {
  return std::make_unique<NoDiffusivity>();
}

}  // namespace polyseg::transport::detail
