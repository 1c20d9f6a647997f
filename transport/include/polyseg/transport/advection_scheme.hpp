#pragma once
// Advection schemes: the upwind-side face value of a cell quantity (MUSCL form).
//
// For a face with velocity w, let q_u be the upwind cell value, q_uu the cell beyond it and
// q_d the downwind cell. A scheme returns the limited slope s(q_u - q_uu, q_d - q_u) and the
// face value is q_u + s/2. The operator reconstructs the WEIGHT phi_a and the NODE xi_a
// this way (not sigma_a) and fluxes phi_f w and phi_f xi_f w for phi_a and sigma_a:
// a face node then lies between the neighbouring cells' nodes, which keeps nodes inside the
// initial size range (see TransportOperator for the step bound).
//
// Registered: "upwind" (s = 0, first order, the thesis's scheme), "limited" (van Leer's
// limiter, second order away from extrema), "limited-minmod". All satisfy
// 0 <= s/(q_u - q_uu) <= 2 and 0 <= s/(q_d - q_u) <= 2 and s = 0 at extrema, which gives:
// forward-Euler positivity of phi and node bounds for dt * sum_out(|w|/h) <= cfl(), with
// cfl = 1 for upwind and 1/4 for the limited schemes (1/2 for positivity alone).
#include <memory>
#include <string>
#include <vector>

namespace polyseg::transport {

struct SchemeInfo {
  std::string name;
  std::string description;
  int order = 1;
  double cfl = 1.0;  ///< forward-Euler bound for positivity and node bounds
  /// Cells upwind of a face that its value reads (1: the upwind cell; 2: also the one beyond),
  /// which sets the Jacobian band of the advective terms.
  int stencil_reach = 1;
};

class AdvectionScheme {
 public:
  virtual ~AdvectionScheme() = default;
  virtual const SchemeInfo& info() const = 0;
  /// Limited slope from the backward and forward differences of the upwind cell.
  virtual double slope(double backward, double forward) const = 0;
  /// d slope / d backward and d slope / d forward (the exact Jacobian; at a limiter's kink the
  /// derivative of the branch slope() takes).
  virtual void slope_derivatives(double backward, double forward, double& d_backward,
                                 double& d_forward) const = 0;
};

/// Throws std::invalid_argument for an unknown name, listing the valid ones.
std::unique_ptr<AdvectionScheme> make_advection_scheme(const std::string& name);
std::vector<std::string> advection_scheme_names();
std::vector<SchemeInfo> advection_scheme_catalog();

}  // namespace polyseg::transport
