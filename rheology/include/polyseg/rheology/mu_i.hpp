#pragma once
// The mu(I) friction law of the GDR MiDi rheology with the moment-averaged diameter.
//
//   mu(I) = mu_s + (mu_2 - mu_s) / (I_0 / I + 1)          thesis Eq. 2.41
//   I     = d gamma_dot / sqrt(p / rho*),  d = M_1 / M_0    thesis Eqs. 2.50, 5.28
//
// mu is dimensionless; d [m], gamma_dot [1/s], p [Pa], rho* [kg/m^3] (intrinsic grain
// density, not the bulk density nu rho*). mu(I) rises monotonically from mu_s at I = 0 to
// mu_2 as I -> infinity, so the inverse exists only for mu in (mu_s, mu_2).
// The scalar functions are safe in hot loops (no exceptions, no allocation); only validate()
// and the inverse throw.
namespace polyseg::rheology {

struct MuIParameters {
  double mu_s = 0.0;  ///< static friction coefficient [-]
  double mu_2 = 0.0;  ///< limiting friction coefficient at large I [-]
  double I0 = 0.0;    ///< inertial-number scale of the transition [-]

  /// Throws InputError naming the key unless all are finite with 0 < mu_s < mu_2 and I0 > 0.
  void validate() const;
};

/// mu(I) of Eq. 2.41 for I >= 0 (I = +infinity gives mu_2; a negative or NaN I gives mu_s).
double friction(double inertial_number, const MuIParameters& parameters);

/// d mu / d I = (mu_2 - mu_s) I0 / (I0 + I)^2, for I >= 0 (0 at I = +infinity).
double friction_derivative(double inertial_number, const MuIParameters& parameters);

/// The inertial number with mu(I) = mu: I = I0 (mu - mu_s) / (mu_2 - mu).
/// Throws NoSteadyFlow unless mu_s < mu < mu_2 (the message gives the inclinations
/// atan(mu_s) < theta < atan(mu_2) in degrees, for which mu = tan(theta) is admissible).
double inertial_number_for_friction(double mu, const MuIParameters& parameters);

/// I = d |gamma_dot| / sqrt(p / rho*) of Eq. 5.28. Requires d >= 0, p > 0, rho* > 0
/// (asserted; at the free surface p = 0 and I is unbounded: callers handle it there).
double inertial_number(double mean_diameter, double shear_rate, double pressure, double rho_star);

}  // namespace polyseg::rheology
