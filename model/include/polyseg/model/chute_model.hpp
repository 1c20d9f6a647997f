#pragma once
// The chute model of a scene: transport of the DQMOM weights and weighted nodes (transport/)
// two-way coupled to the flow (rheology/) through the moment-averaged diameter M1/M0, as one
// ODE system for the integrators.
//
// State layout (cell-major, so the implicit Jacobian is banded): per cell the n weights
// phi_a, the n weighted nodes sigma_a and, for a transient flow, the velocity u. Per RHS
// evaluation the flow fields are recomputed from the state: d = sum sigma / sum phi per cell,
// then gamma_dot and u from the scene's flow model (flow_model.hpp: prescribed, fully
// developed, transient). Explicit part: advection by v_b + v_s (Eqs. 5.17-5.18);
// implicit part: diffusion, DQMOM sources (Eqs. 5.20-5.22) and the flow model's own equations
// (the viscous momentum term of the transient flow).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "polyseg/integrators/integrator.hpp"
#include "polyseg/model/flow_model.hpp"
#include "polyseg/model/scene.hpp"
#include "polyseg/rheology/chute_column.hpp"
#include "polyseg/rheology/mu_i.hpp"
#include "polyseg/transport/transport.hpp"

namespace polyseg::model {

/// Cell fields of one state, for output (cells in transport order: z fastest).
struct CellFields {
  int nodes = 0;
  std::vector<double> phi, xi, sigma;  ///< cells x nodes
  std::vector<double> moments;         ///< cells x 4 (M0..M3)
  std::vector<double> mean_diameter, velocity, shear_rate, inertial_number, pressure;
};

class ChuteModel {
 public:
  explicit ChuteModel(const Scene& scene);

  int nodes() const { return nodes_; }
  int cells() const { return cells_; }
  std::size_t state_size() const { return static_cast<std::size_t>(cells_) * stride_; }
  const Scene& scene() const { return scene_; }

  /// The scene's initial state (weights and weighted nodes from the initial PSD, u = 0).
  std::vector<double> initial_state() const;
  /// The smallest and largest size of the initial PSD (the bounds of every node).
  double smallest_size() const { return size_min_; }
  double largest_size() const { return size_max_; }

  /// The ODE system; with numerics.jacobian = "exact" and an exact Jacobian available
  /// (exact_jacobian_unavailable() empty) it carries jacobian().
  integrators::OdeSystem ode_system();
  /// The exact Jacobian (chute_jacobian.cpp): d(f_E + f_I)/dy when all_terms, else d f_I/dy:
  /// the transport operator's (advection only when all_terms), the flow model's own rows, and
  /// their coupling through the shear rates (d gamma_dot / du) and M1/M0 (d d / d(phi, sigma)).
  void jacobian(std::span<const double> y, bool all_terms, integrators::JacobianMatrix& out) const;
  /// Why this scene has no exact Jacobian (a grid with x cells, more than 4 nodes, a flow model
  /// without derivatives); empty when it has one.
  std::string exact_jacobian_unavailable() const;
  /// "exact" or "difference quotients", as ode_system() builds it.
  std::string jacobian_name() const;
  /// The scene's integrator settings. numerics.absolute_tolerance applies to the weights;
  /// the weighted nodes get it times the largest initial size [m] and the velocity times
  /// 1 m/s, so that every component is controlled in its own unit.
  integrators::IntegratorSettings integrator_settings() const;
  void fields(std::span<const double> y, CellFields& out) const;
  /// Sum over cells of M_k (cell volume weighted) for the conservation checks.
  double total_moment(std::span<const double> y, int k) const;
  /// Widens [min_weight, ...] and [min_node, max_node] by state y; nodes whose weight is at
  /// or below the model's min_weight (sizes that are integration noise) are not counted.
  void extend_extremes(std::span<const double> y, double& min_weight, double& min_node,
                       double& max_node) const;
  /// Projects negative weights and out-of-range nodes back and counts them.
  transport::ClipReport clip(std::span<double> y) const;
  /// DQMOM source statistics of state y (the per-cell solve outcomes).
  transport::SourceStats source_stats(std::span<const double> y) const;

 private:
  /// Clamped M1/M0 of cell c (Eq. 2.50); with `free_m0`, also the cell's M0 where M1/M0 is not
  /// clamped and 0 where it is (the exact Jacobian's d(M1/M0)/d(phi, sigma) = (-M1/M0, 1)/M0).
  double cell_mean_diameter(std::size_t c, std::span<const double> y, double* free_m0) const;
  void update_flow(std::span<const double> y) const;
  void explicit_rhs(std::span<const double> y, std::span<double> ydot) const;
  void implicit_rhs(std::span<const double> y, std::span<double> ydot) const;
  /// Both parts with one update_flow (the "implicit" methods' right-hand side).
  void combined_rhs(std::span<const double> y, std::span<double> ydot) const;
  /// ydot += the terms of each part, for the flow fields of the last update_flow.
  void add_explicit_terms(std::span<const double> y, std::span<double> ydot) const;
  void add_implicit_terms(std::span<const double> y, std::span<double> ydot) const;

  Scene scene_;
  int nodes_;
  int cells_;
  std::size_t stride_;
  std::size_t velocity_offset_;
  double size_min_, size_max_;
  rheology::ChuteColumn column_;
  rheology::MuIParameters mu_i_;
  std::unique_ptr<transport::TransportOperator> transport_;
  std::unique_ptr<FlowModel> flow_;
  mutable std::vector<double> mean_diameter_, shear_rate_, velocity_x_, pressure_, scratch_;
  /// Per cell M0 where M1/M0 is not clamped, 0 where it is, for the Jacobian being built.
  mutable std::vector<double> free_m0_;
};

}  // namespace polyseg::model
