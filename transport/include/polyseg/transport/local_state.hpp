#pragma once
// The local state a closure sees: everything at one cell centre or one face.
//
// Contract for closures: they receive this struct and a parameter set, nothing else (no
// globals, no look-up of fields by name). Weights and nodes are the local quadrature
// (thesis Eq. 5.14); moments M_k = sum_a phi_a xi_a^k (Eq. 5.19) are precomputed for
// k = 0..3, and mean_diameter = M1/M0 (Eq. 2.50), 0 when M0 <= 0 or M1 <= 0 (a closure
// must then return zero rather than divide by it). A node whose weight is below the
// operator's min_weight has no defined size: its node entry holds the local mean diameter.
//
// The state is a template of its scalar so that a closure written once as a template of it
// (differentiable.hpp) is evaluated in double and differentiated with dual numbers (dual.hpp);
// the constants of the material stay double.
#include <span>

namespace polyseg::transport {

template <class Scalar>
struct BasicLocalState {
  int nodes = 0;
  std::span<const Scalar> weights;         ///< phi_a [-] (void-free volume fractions)
  std::span<const Scalar> node_sizes;      ///< xi_a [m]
  Scalar moments[4] = {0, 0, 0, 0};        ///< M_0..M_3
  Scalar mean_diameter = 0.0;              ///< M1/M0 [m]
  Scalar shear_rate = 0.0;                 ///< |gamma_dot| [1/s]
  Scalar pressure = 0.0;                   ///< [Pa]
  double gravity = 0.0;                    ///< g [m/s^2]
  double inclination = 0.0;                ///< theta [rad]
  double cos_inclination = 1.0;            ///< cos(theta), precomputed
  double sin_inclination = 0.0;            ///< sin(theta), precomputed
  double intrinsic_density = 0.0;          ///< rho* [kg/m^3]
  std::span<const double> node_densities;  ///< per node [kg/m^3] (empty: all rho*)
  double solid_fraction = 0.0;             ///< nu [-]
};

using LocalState = BasicLocalState<double>;

/// Sets moments M_0..M_3 and mean_diameter (the contract above) from the state's weights and
/// node sizes, for the double state and its dual lift alike.
template <class Scalar>
void set_moments(BasicLocalState<Scalar>& state) {
  Scalar m[4] = {0, 0, 0, 0};
  for (int a = 0; a < state.nodes; ++a) {
    const Scalar& phi = state.weights[a];
    const Scalar& x = state.node_sizes[a];
    m[0] += phi;
    m[1] += phi * x;
    m[2] += phi * x * x;
    m[3] += phi * x * x * x;
  }
  for (int k = 0; k < 4; ++k) state.moments[k] = m[k];
  state.mean_diameter = m[0] > 0.0 && m[1] > 0.0 ? m[1] / m[0] : Scalar(0.0);
}

}  // namespace polyseg::transport
