#pragma once
// Diffusivity closures D [m^2/s] of the remixing flux -D grad(phi_a) (thesis Eq. 5.8; one
// D for all nodes, as the DQMOM sources of Eq. 5.20 assume).
//
// Contract: compute() receives a LocalState and returns D >= 0; never throws, never
// allocates, never NaN/Inf. Registered: "none" (D = 0: the operator then computes neither
// diffusion fluxes nor DQMOM sources), "constant" (D), "shear" (D = b |gamma_dot| d^2 with
// the moment-averaged diameter d = M1/M0, as thesis Eq. 6.9), "shear_mean_square"
// (D = b |gamma_dot| M2/M0). DifferentiableDiffusivity (differentiable.hpp) gives compute() and
// exact derivatives() from one formula templated on its scalar.
#include <memory>
#include <string>
#include <vector>

#include "polyseg/transport/closure_parameters.hpp"
#include "polyseg/transport/local_state.hpp"
#include "polyseg/transport/segregation_velocity.hpp"

namespace polyseg::transport {

class Diffusivity {
 public:
  virtual ~Diffusivity() = default;
  virtual const ClosureInfo& info() const = 0;
  virtual double compute(const LocalState& state) const = 0;
  /// gradient[j] = dD/d(input j) of compute() at `state`, j < 2n + 2 in the order of
  /// kMaxLocalInputs (segregation_velocity.hpp).
  virtual void derivatives(const LocalState& state, double* gradient) const = 0;
  /// True when D = 0 for every state: no diffusion and no sources are computed at all.
  virtual bool identically_zero() const { return false; }
  /// False only when D never reads LocalState::shear_rate. A caller that builds Jacobian
  /// bands from the stencil needs it (a cell shear rate reaches the neighbours' velocities);
  /// the safe default is true.
  virtual bool depends_on_shear_rate() const { return true; }
  /// True when D reads nothing of LocalState (a constant): the operator then evaluates it once
  /// per call instead of once per cell.
  virtual bool independent_of_state() const { return false; }
};

/// Throws std::invalid_argument for an unknown name (listing the valid ones), missing or
/// out-of-range parameters and unused keys.
std::unique_ptr<Diffusivity> make_diffusivity(const std::string& name,
                                              ClosureParameters& parameters);
std::vector<std::string> diffusivity_names();
std::vector<ClosureInfo> diffusivity_catalog();

}  // namespace polyseg::transport
