// Diffusivity "constant": D uniform, as the thesis assumes in chapter 5 (D = 1.2e-5 m^2/s
// for the periodic chute).
#include "plugins.hpp"

namespace polyseg::transport::detail {

namespace {

class ConstantDiffusivity final : public DifferentiableDiffusivity<ConstantDiffusivity> {
 public:
  explicit ConstantDiffusivity(const ClosureParameters& parameters)
      : value_(parameters.required("D", "diffusivity D [m^2/s]")) {}
  const ClosureInfo& info() const override { return constant_diffusivity_info(); }
  template <class T>
  T diffusivity(const BasicLocalState<T>&) const {
    return T(value_);
  }
  bool identically_zero() const override { return value_ == 0.0; }
  bool depends_on_shear_rate() const override { return false; }
  bool independent_of_state() const override { return true; }

 private:
  double value_;
};

}  // namespace

const ClosureInfo& constant_diffusivity_info() {
  static const ClosureInfo info{"constant",
                                "uniform diffusivity D (thesis section 5.2.2)",
                                {{.name = "D",
                                  .unit = "m^2/s",
                                  .description = "diffusivity (thesis: 1.2e-5)",
                                  .minimum = 0.0,
                                  .example = 1.2e-5}}};
  return info;
}

std::unique_ptr<Diffusivity> make_constant_diffusivity(const ClosureParameters& parameters) {
  return std::make_unique<ConstantDiffusivity>(parameters);
}

}  // namespace polyseg::transport::detail
