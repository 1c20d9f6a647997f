// Flow model "transient": the momentum equation of the column from rest (thesis Eq. 2.21 with
// the mu(I) viscosity of the local M1/M0), one velocity unknown per cell; the segregation
// fluxes use the compact face shear rates |u_j - u_{j-1}|/dz (rheology/momentum.hpp).
#include <array>
#include <iostream>

#include "flow_plugins.hpp"
#include "polyseg/rheology/flow_regime.hpp"
#include "polyseg/rheology/momentum.hpp"

namespace polyseg::model::detail {
namespace {

class TransientFlow final : public FlowModel {
 public:
  explicit TransientFlow(const FlowSetup& setup)
      : momentum_(setup.column, setup.mu_i, setup.scene.flow.regularisation_shear_rate),
        stride_(setup.stride),
        velocity_offset_(setup.velocity_offset),
        face_shear_rate_(static_cast<std::size_t>(setup.scene.geometry.cells_z) + 1) {
    for (auto& part : jacobian_)
      part.resize(static_cast<std::size_t>(setup.scene.geometry.cells_z));
  }

  const FlowModelInfo& info() const override { return transient_flow_info(); }

  void update(std::span<const double> y, std::span<const double>, std::span<double> shear_rate,
              std::span<double> velocity) override {
    const rheology::ColumnStatus status =
        momentum_.shear_rate_faces(y, stride_, velocity_offset_, face_shear_rate_);
    if (status.ok())
      rheology::MomentumOperator::cell_shear_rates_from_faces(face_shear_rate_, shear_rate);
    require_ok(status, "momentum");
    for (std::size_t c = 0; c < velocity.size(); ++c)
      velocity[c] = y[c * stride_ + velocity_offset_];
  }

  std::span<const double> face_shear_rates() const override { return face_shear_rate_; }

  bool differentiable() const override { return true; }

  FieldGradient face_shear_rate_gradient(std::span<const double> y, int face) const override {
    double below = 0.0, above = 0.0;
    momentum_.face_shear_rate_derivative(y, stride_, velocity_offset_, face, below, above);
    FieldGradient gradient;
    if (above != 0.0) add(gradient, face, above);
    if (below != 0.0) add(gradient, face - 1, below);
    return gradient;
  }

  FieldGradient cell_shear_rate_gradient(std::span<const double> y, int cell) const override {
    // The mean of the cell's two face values (MomentumOperator::cell_shear_rates_from_faces).
    FieldGradient gradient;
    for (int face : {cell, cell + 1}) {
      const FieldGradient part = face_shear_rate_gradient(y, face);
      for (int i = 0; i < part.count; ++i) {
        const std::size_t index = part.index[i];
        int k = 0;
        while (k < gradient.count && gradient.index[k] != index) ++k;
        if (k == gradient.count) {
          gradient.index[gradient.count] = index;
          gradient.value[gradient.count++] = 0.0;
        }
        gradient.value[k] += 0.5 * part.value[i];
      }
    }
    return gradient;
  }

  void add_jacobian(std::span<const double> y, std::span<const double> mean_diameter,
                    FlowJacobianSink& sink) const override {
    const std::size_t nz = face_shear_rate_.size() - 1;
    require_ok(
        momentum_.jacobian(y, stride_, velocity_offset_, mean_diameter, {jacobian_[0].data(), nz},
                           {jacobian_[1].data(), nz}, {jacobian_[2].data(), nz}),
        "momentum");
    require_ok(momentum_.diameter_jacobian(y, stride_, velocity_offset_, mean_diameter,
                                           {jacobian_[3].data(), nz}, {jacobian_[4].data(), nz},
                                           {jacobian_[5].data(), nz}),
               "momentum");
    for (std::size_t j = 0; j < nz; ++j) {
      const std::size_t row = j * stride_ + velocity_offset_;
      for (int side = 0; side < 3; ++side) {
        if (j + side < 1 || j + side > nz) continue;  // cells j - 1, j, j + 1 that exist
        const std::size_t cell = j + side - 1;
        sink.state(row, cell * stride_ + velocity_offset_, jacobian_[side][j]);
        sink.mean_diameter(row, cell, jacobian_[3 + side][j]);
      }
    }
  }

  void add_rhs(std::span<const double> y, std::span<const double> mean_diameter,
               std::span<double> ydot) const override {
    require_ok(momentum_.add_rhs(y, stride_, velocity_offset_, mean_diameter, ydot), "momentum");
  }

 private:
  /// Adds d/du of cell `cell` to a gradient.
  void add(FieldGradient& gradient, int cell, double value) const {
    gradient.index[gradient.count] = static_cast<std::size_t>(cell) * stride_ + velocity_offset_;
    gradient.value[gradient.count++] = value;
  }

  rheology::MomentumOperator momentum_;
  std::size_t stride_, velocity_offset_;
  std::vector<double> face_shear_rate_;
  /// d(du/dt)/du and d(du/dt)/d(M1/M0) of the cells below, at and above (momentum.hpp).
  mutable std::array<std::vector<double>, 6> jacobian_;
};

}  // namespace

const FlowModelInfo& transient_flow_info() {
  static const FlowModelInfo info{
      "transient",
      "momentum equation of the column from rest (Eq. 2.21, mu(I) viscosity of the local M1/M0); "
      "one velocity unknown per cell, z only",
      1,
      true,
      true,
      1};
  return info;
}

std::unique_ptr<FlowModel> make_transient_flow(const FlowSetup& setup) {
  const rheology::FlowRegimeReport regime =
      rheology::classify_flow_regime(setup.column.inclination, setup.mu_i);
  if (regime.regime != rheology::FlowRegime::steady)
    std::cerr << "polyseg: warning: " << regime.message << "\n";
  return std::make_unique<TransientFlow>(setup);
}

}  // namespace polyseg::model::detail
