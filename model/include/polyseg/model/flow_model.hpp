#pragma once
// Flow models of the chute: where the bulk velocity u and the shear rate |gamma_dot| of every
// cell come from. A flow model is one file plus one registration line in flow_registry.cpp,
// selected by name from the scene (flow.type); its metadata (FlowModelInfo) drives the scene
// reader, `polyseg run --list-closures`, the state layout and the conformance tests.
//
// Registered: "prescribed" (a constant shear rate, no flow solve), "fully_developed"
// (mu(I) = tan(theta) locally, thesis Eq. 2.23 integrated per column) and "transient" (the
// momentum equation Eq. 2.21 from rest, one velocity unknown per cell).
//
// Contract: update() receives the state and the moment-averaged diameter M1/M0 of every cell
// (Eq. 5.28) and writes shear rate and velocity per cell; it never allocates. A bad value
// during a trial step (a non-positive diameter, a non-finite velocity) throws
// std::runtime_error naming the cell, which the integrator turns into a step retry.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "polyseg/model/scene.hpp"
#include "polyseg/rheology/chute_column.hpp"
#include "polyseg/rheology/mu_i.hpp"

namespace polyseg::model {

struct FlowModelInfo {
  std::string name;
  std::string description;
  int unknowns_per_cell = 0;     ///< state entries the model adds per cell (after 2n)
  bool uses_mu_i = true;         ///< reads [flow.rheology] (mu_s, mu_2, I0)
  bool one_dimensional = false;  ///< solves z only: cells_x must be 1
  /// Cells over which the shear rate of one cell depends on the state (0: not on the state),
  /// which widens the implicit Jacobian band of a shear-dependent diffusivity.
  int shear_rate_reach = 0;
  /// The 2D free-surface solver (rheology/flow2d): the scene is a Flow2dSpec, run by
  /// run_flow2d_scene, and there is no column FlowModel to make.
  bool two_dimensional = false;
};

/// What a flow model is built from: the scene, its column and mu(I) law, the state layout.
struct FlowSetup {
  const Scene& scene;
  rheology::ChuteColumn column;
  rheology::MuIParameters mu_i;
  int cells = 0;
  std::size_t stride = 0;           ///< state entries per cell
  std::size_t velocity_offset = 0;  ///< index of the model's first unknown within a cell
};

/// The derivative of one flow-field value with respect to the state: d value / d y[index[i]]
/// = value[i] for i < count, plus d value / d (M1/M0 of cell diameter_cell) = diameter_value.
struct FieldGradient {
  int count = 0;
  std::size_t index[3] = {0, 0, 0};
  double value[3] = {0, 0, 0};
  std::size_t diameter_cell = 0;
  double diameter_value = 0.0;
};

/// Where FlowModel::add_jacobian writes the derivatives of its own rows.
class FlowJacobianSink {
 public:
  virtual ~FlowJacobianSink() = default;
  /// d ydot[row] / d y[column].
  virtual void state(std::size_t row, std::size_t column, double value) = 0;
  /// d ydot[row] / d (M1/M0 of cell).
  virtual void mean_diameter(std::size_t row, std::size_t cell, double value) = 0;
};

class FlowModel {
 public:
  virtual ~FlowModel() = default;
  virtual const FlowModelInfo& info() const = 0;
  virtual void update(std::span<const double> y, std::span<const double> mean_diameter,
                      std::span<double> shear_rate, std::span<double> velocity) = 0;
  /// |gamma_dot| at the cells_z + 1 z faces of the last update (empty: the transport uses the
  /// cell values).
  virtual std::span<const double> face_shear_rates() const { return {}; }
  /// ydot += the model's own equations (the momentum equation of "transient").
  virtual void add_rhs(std::span<const double> y, std::span<const double> mean_diameter,
                       std::span<double> ydot) const;

  /// Exact derivatives (ChuteModel::jacobian): a model that gives them returns true and
  /// overrides the three below; the chute model falls back to difference quotients for the
  /// others and says so in the run summary.
  virtual bool differentiable() const { return false; }
  /// d (face_shear_rates()[face]) / dy and d (cell shear rate) / dy at state y (the last update).
  virtual FieldGradient face_shear_rate_gradient(std::span<const double> y, int face) const;
  virtual FieldGradient cell_shear_rate_gradient(std::span<const double> y, int cell) const;
  /// Adds the derivatives of add_rhs() (its own rows) to `sink`.
  virtual void add_jacobian(std::span<const double> y, std::span<const double> mean_diameter,
                            FlowJacobianSink& sink) const;
};

/// Throws SceneError naming the scene key for an unknown name (listing the valid ones) or a
/// flow that cannot exist (fully developed flow above the steady range of mu(I)).
std::unique_ptr<FlowModel> make_flow_model(const FlowSetup& setup);
const FlowModelInfo& flow_model_info(const std::string& name);
std::vector<FlowModelInfo> flow_model_catalog();
std::vector<std::string> flow_model_names();

}  // namespace polyseg::model
