#include "polyseg/rheology/mu_i.hpp"

#include <cassert>
#include <cmath>
#include <sstream>

#include "polyseg/rheology/errors.hpp"
#include "polyseg/rheology/flow_regime.hpp"

namespace polyseg::rheology {

void MuIParameters::validate() const {
  auto fail = [](const char* key, double value, const char* allowed) {
    std::ostringstream message;
    message << "mu(I) parameter '" << key << "' = " << value << " is invalid: " << allowed;
    throw InputError(message.str());
  };
  if (!std::isfinite(mu_s) || mu_s <= 0.0) fail("mu_s", mu_s, "must be finite and > 0");
  if (!std::isfinite(mu_2) || mu_2 <= mu_s) {
    std::ostringstream allowed;
    allowed << "must be finite and > mu_s = " << mu_s;
    fail("mu_2", mu_2, allowed.str().c_str());
  }
  if (!std::isfinite(I0) || I0 <= 0.0) fail("I0", I0, "must be finite and > 0");
}

double friction(double inertial_number, const MuIParameters& parameters) {
  if (!(inertial_number > 0.0)) return parameters.mu_s;
  // Eq. 2.41 as written: I0 / I -> 0 for I -> infinity gives mu_2 without an inf/inf.
  return parameters.mu_s +
         (parameters.mu_2 - parameters.mu_s) / (parameters.I0 / inertial_number + 1.0);
}

double friction_derivative(double inertial_number, const MuIParameters& parameters) {
  const double I = inertial_number > 0.0 ? inertial_number : 0.0;
  if (std::isinf(I)) return 0.0;
  const double denominator = parameters.I0 + I;
  return (parameters.mu_2 - parameters.mu_s) * parameters.I0 / (denominator * denominator);
}

double inertial_number_for_friction(double mu, const MuIParameters& parameters) {
  parameters.validate();
  if (!(mu > parameters.mu_s && mu < parameters.mu_2)) {
    std::ostringstream message;
    message << "no steady mu(I) flow: friction mu = " << mu << " is outside (mu_s, mu_2) = ("
            << parameters.mu_s << ", " << parameters.mu_2 << "); mu(I) = tan(theta) needs "
            << admissible_inclinations(parameters)
            << (mu <= parameters.mu_s ? " (below: the flow arrests)"
                                      : " (above: the flow accelerates)");
    throw NoSteadyFlow(message.str());
  }
  return parameters.I0 * (mu - parameters.mu_s) / (parameters.mu_2 - mu);
}

double inertial_number(double mean_diameter, double shear_rate, double pressure, double rho_star) {
  assert(mean_diameter >= 0.0 && pressure > 0.0 && rho_star > 0.0);
  return mean_diameter * std::abs(shear_rate) / std::sqrt(pressure / rho_star);
}

}  // namespace polyseg::rheology
