// Diffusivity "shear_mean_square": D = b |gamma_dot| <d^2> with the local volume-weighted
// mean square size <d^2> = M2/M0, the shear-rate scaling D = b |gamma_dot| d^2 of thesis
// Eq. 6.9 and of the DEM fits of Fan et al. (J. Fluid Mech. 741, 2014; D = 0.042 gamma_dot d^2)
// and Schlick et al. (2016) with the sizes of the local mixture entering as d_a^2, not as
// (M1/M0)^2: <d^2> = (M1/M0)^2 + var(d), so a wider local PSD diffuses more.
// One D for all nodes, as the DQMOM sources of Eq. 5.20 assume. (A per-node D_a = b |gamma_dot|
// d_a d, the other local-size form, averages over the mixture, sum_a c_a D_a, to exactly the
// "shear" closure.)
#include <cmath>

#include "plugins.hpp"

namespace polyseg::transport::detail {

namespace {

class ShearMeanSquareDiffusivity final
    : public DifferentiableDiffusivity<ShearMeanSquareDiffusivity> {
 public:
  explicit ShearMeanSquareDiffusivity(const ClosureParameters& parameters)
      : coefficient_(parameters.required("b", "dimensionless diffusion coefficient b [-]")) {}
  const ClosureInfo& info() const override { return shear_mean_square_diffusivity_info(); }
  template <class T>
  T diffusivity(const BasicLocalState<T>& state) const {
    using std::abs;
    const T& m0 = state.moments[0];
    const T mean_square = m0 > 0.0 && state.moments[2] > 0.0 ? state.moments[2] / m0 : T(0.0);
    return coefficient_ * abs(state.shear_rate) * mean_square;
  }
  bool identically_zero() const override { return coefficient_ == 0.0; }

 private:
  double coefficient_;
};

}  // namespace

const ClosureInfo& shear_mean_square_diffusivity_info() {
  static const ClosureInfo info{
      "shear_mean_square",
      "shear-rate diffusivity with the local mean square size: D = b |gamma_dot| M2/M0 (Fan et "
      "al. JFM 2014, Schlick et al. JFM 2016 with d^2 averaged over the local mixture)",
      {{.name = "b",
        .unit = "-",
        .description = "dimensionless diffusion coefficient (Fan et al. 2014: 0.042; the "
                       "project's DEM: 0.046)",
        .minimum = 0.0,
        .example = 0.042}}};
  return info;
}

std::unique_ptr<Diffusivity> make_shear_mean_square_diffusivity(
    const ClosureParameters& parameters) {
  return std::make_unique<ShearMeanSquareDiffusivity>(parameters);
}

}  // namespace polyseg::transport::detail
