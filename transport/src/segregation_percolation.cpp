// Segregation velocity "percolation": the thesis's multi-component kinetic-sieving closure
// (chapter 4, Eqs. 4.8, 4.10, 4.13-4.15). A grain of size xi_a finds a void larger than
// itself in both directions normal to gravity with the probability
//   P_a = exp(-3 (xi_a/d) nu/(1 - nu))                         (Eq. 4.8, d = M1/M0),
// percolates at A |gamma_dot| d P_a/(1 - P_a) downwards (Eq. 4.10), and squeeze expulsion
// returns the mixture's mean (Eq. 4.13), so the net velocity (Eq. 4.15), z up, is
//   v_s,z,a = -A |gamma_dot| d (P_a/(1 - P_a) - sum_b c_b P_b/(1 - P_b)),   c_b = phi_b/M0,
// and sum_a phi_a v_s,a = 0 (Eq. 4.17). nu is the scene's solid fraction; v_s,x = 0.
#include <algorithm>
#include <cmath>

#include "plugins.hpp"

namespace polyseg::transport::detail {

namespace {

class PercolationSegregation final : public DifferentiableSegregation<PercolationSegregation> {
 public:
  explicit PercolationSegregation(const ClosureParameters& parameters)
      : coefficient_(parameters.required("A", "percolation coefficient A [-]")) {}

  const ClosureInfo& info() const override { return percolation_segregation_info(); }

  template <class T>
  void velocities(const BasicLocalState<T>& state, T* velocity_x, T* velocity_z) const {
    using std::abs;
    using std::expm1;
    const double nu = state.solid_fraction;
    if (!zero_velocities_unless_mixture(state, velocity_x, velocity_z) || !(nu > 0.0 && nu < 1.0))
      return;
    const T& mean = state.mean_diameter;
    const T exponent = (3.0 * nu / (1.0 - nu)) / mean;
    for (int a = 0; a < state.nodes; ++a) {
      // P/(1 - P) = 1/(exp(x) - 1) with x = -ln P > 0 (expm1 keeps it exact for small x).
      const T x = state.node_sizes[a] > 0.0 ? exponent * state.node_sizes[a] : T(0.0);
      velocity_z[a] = x > 0.0 ? 1.0 / expm1(x) : T(0.0);
    }
    relative_to_mixture(state, -coefficient_ * abs(state.shear_rate) * mean, velocity_z);
  }

 private:
  double coefficient_;
};

}  // namespace

const ClosureInfo& percolation_segregation_info() {
  static const ClosureInfo info{
      .name = "percolation",
      .description =
          "thesis chapter 4 kinetic sieving with squeeze expulsion, Eqs. 4.8-4.15: "
          "v_s,z = -A |gamma_dot| (M1/M0) (P_a/(1-P_a) - mean), P_a = exp(-3 "
          "xi_a/(M1/M0) nu/(1-nu)); v_s,x = 0",
      .parameters = {{.name = "A",
                      .unit = "-",
                      .description = "percolation coefficient (thesis Table 4.1: 50)",
                      .minimum = 0.0,
                      .minimum_exclusive = true,
                      .maximum = 1e4,
                      .example = 50.0}},
      .moves_no_net_volume = true};
  return info;
}

std::unique_ptr<SegregationVelocity> make_percolation_segregation(
    const ClosureParameters& parameters) {
  return std::make_unique<PercolationSegregation>(parameters);
}

}  // namespace polyseg::transport::detail
