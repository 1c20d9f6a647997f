#include "polyseg/rheology/flow_regime.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "polyseg/rheology/errors.hpp"

namespace polyseg::rheology {
namespace {

double degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// Bounds of the dense inertial regime, thesis Sec. 2.2.2.2.
constexpr double kDenseRegimeMin = 1e-3;
constexpr double kDenseRegimeMax = 0.3;

}  // namespace

std::string admissible_inclinations(const MuIParameters& parameters) {
  return fixed(degrees(std::atan(parameters.mu_s)), 2) + " deg < theta < " +
         fixed(degrees(std::atan(parameters.mu_2)), 2) + " deg";
}

FlowRegimeReport classify_flow_regime(double inclination, const MuIParameters& parameters) {
  parameters.validate();
  if (!std::isfinite(inclination) || inclination < 0.0 || inclination >= std::numbers::pi / 2) {
    std::ostringstream message;
    message << "inclination = " << inclination << " rad is invalid: must be in [0, pi/2)";
    throw InputError(message.str());
  }
  const double tan_theta = std::tan(inclination);
  FlowRegimeReport report;
  std::ostringstream message;
  message << "theta = " << fixed(degrees(inclination), 2)
          << " deg: tan(theta) = " << fixed(tan_theta, 4) << ", (mu_s, mu_2) = (" << parameters.mu_s
          << ", " << parameters.mu_2 << "); ";
  if (tan_theta <= parameters.mu_s) {
    report.regime = FlowRegime::arrests;
    message << "tan(theta) <= mu_s: friction exceeds gravity, the flow decelerates and stops "
               "(no steady flow; steady flow needs "
            << admissible_inclinations(parameters) << ")";
  } else if (tan_theta >= parameters.mu_2) {
    report.regime = FlowRegime::accelerates;
    message << "tan(theta) >= mu_2: friction cannot balance gravity, the flow accelerates "
               "without bound (no steady flow; steady flow needs "
            << admissible_inclinations(parameters) << ")";
  } else {
    report.regime = FlowRegime::steady;
    report.inertial_number = inertial_number_for_friction(tan_theta, parameters);
    report.outside_dense_regime =
        report.inertial_number < kDenseRegimeMin || report.inertial_number > kDenseRegimeMax;
    message << "steady flow with I_theta = " << fixed(report.inertial_number, 4);
    if (report.outside_dense_regime)
      message << " (outside the dense regime " << kDenseRegimeMin << " < I < " << kDenseRegimeMax
              << " where mu(I) is calibrated)";
  }
  report.message = message.str();
  return report;
}

const char* to_string(FlowRegime regime) {
  switch (regime) {
    case FlowRegime::arrests:
      return "arrests";
    case FlowRegime::steady:
      return "steady";
    case FlowRegime::accelerates:
      return "accelerates";
  }
  return "unknown";
}

}  // namespace polyseg::rheology
