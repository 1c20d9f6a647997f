#pragma once
// Does a steady, fully developed chute flow exist at inclination theta?
//
// On a uniform layer the shear stress is tan(theta) times the pressure at every depth, so a
// steady state needs mu(I) = tan(theta) (thesis Eq. 2.41 with Eq. 2.39), which has a solution
// iff mu_s < tan(theta) < mu_2:
//   tan(theta) <= mu_s : friction exceeds gravity at every I, the bed decelerates and stops;
//   tan(theta) >= mu_2 : friction never balances gravity, the flow accelerates without bound;
//   otherwise          : steady Bagnold flow with I = I_theta.
// The thesis (Sec. 2.2.2.2) calls 1e-3 < I < 0.3 the dense inertial regime; a steady state
// whose I_theta lies outside it is flagged, since mu(I) is only calibrated there.
#include <string>

#include "polyseg/rheology/mu_i.hpp"

namespace polyseg::rheology {

enum class FlowRegime { arrests, steady, accelerates };

struct FlowRegimeReport {
  FlowRegime regime = FlowRegime::steady;
  /// I_theta with mu(I_theta) = tan(theta) for a steady regime, 0 otherwise.
  double inertial_number = 0.0;
  /// Steady but I_theta outside the dense regime 1e-3 < I < 0.3.
  bool outside_dense_regime = false;
  /// One or two sentences for the user: the regime, tan(theta) against (mu_s, mu_2), and the
  /// admissible inclination range in degrees.
  std::string message;
};

/// Classifies inclination theta [rad] (0 <= theta < pi/2, else InputError) for `parameters`
/// (validated).
FlowRegimeReport classify_flow_regime(double inclination, const MuIParameters& parameters);

/// "atan(mu_s) < theta < atan(mu_2)" with both bounds in degrees (two decimals).
std::string admissible_inclinations(const MuIParameters& parameters);

/// Lower-case name of a regime ("arrests", "steady", "accelerates").
const char* to_string(FlowRegime regime);

}  // namespace polyseg::rheology
