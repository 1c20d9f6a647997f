// ChuteModel::jacobian: the exact Jacobian of the coupled column. The transport operator gives
// the derivatives of its rates with respect to the state and to the shear rates it is given
// (transport/src/jacobian.cpp), the flow model those of its own rows with respect to its
// unknowns and to M1/M0, and the shear rates' and M1/M0's derivatives with respect to the state
// close the chain:
//   d gamma_dot / du (FlowModel::face_shear_rate_gradient, cell_shear_rate_gradient),
//   d (M1/M0) / d phi_a = -M1/M0^2, d (M1/M0) / d sigma_a = 1/M0 (zero where it is clamped).
#include <string>

#include "polyseg/model/chute_model.hpp"

namespace polyseg::model {

namespace {

/// Writes both the transport's and the flow model's derivatives into the integrator's matrix,
/// chaining the flow-field sensitivities.
class ChainedSink final : public transport::JacobianSink, public FlowJacobianSink {
 public:
  ChainedSink(integrators::JacobianMatrix& out, const FlowModel& flow, std::span<const double> y,
              std::size_t stride, int nodes, std::span<const double> mean_diameter,
              std::span<const double> free_m0)
      : out_(out),
        flow_(flow),
        y_(y),
        stride_(stride),
        nodes_(nodes),
        mean_diameter_(mean_diameter),
        free_m0_(free_m0) {}

  void state(std::size_t row, std::size_t column, double value) override {
    out_.add(row, column, value);
  }
  void face_shear_rate(std::size_t row, std::size_t face, double value) override {
    add_gradient(row, flow_.face_shear_rate_gradient(y_, static_cast<int>(face)), value);
  }
  void cell_shear_rate(std::size_t row, std::size_t cell, double value) override {
    add_gradient(row, flow_.cell_shear_rate_gradient(y_, static_cast<int>(cell)), value);
  }
  void mean_diameter(std::size_t row, std::size_t cell, double value) override {
    // d = M1/M0: d d / d sigma_a = 1/M0, d d / d phi_a = -d/M0; none where d is clamped
    // (ChuteModel::cell_mean_diameter).
    const double m0 = free_m0_[cell];
    if (m0 == 0.0) return;
    const double d = mean_diameter_[cell];
    for (int a = 0; a < nodes_; ++a) {
      out_.add(row, cell * stride_ + a, -value * d / m0);
      out_.add(row, cell * stride_ + nodes_ + a, value / m0);
    }
  }

 private:
  void add_gradient(std::size_t row, const FieldGradient& gradient, double value) {
    for (int i = 0; i < gradient.count; ++i)
      out_.add(row, gradient.index[i], value * gradient.value[i]);
    if (gradient.diameter_value != 0.0)
      mean_diameter(row, gradient.diameter_cell, value * gradient.diameter_value);
  }

  integrators::JacobianMatrix& out_;
  const FlowModel& flow_;
  std::span<const double> y_;
  std::size_t stride_;
  int nodes_;
  std::span<const double> mean_diameter_, free_m0_;
};

}  // namespace

std::string ChuteModel::exact_jacobian_unavailable() const {
  if (scene_.geometry.cells_x > 1)
    return "the exact Jacobian covers a single column (geometry.cells_x = 1)";
  if (!transport_->exact_jacobian())
    return "the exact Jacobian covers up to " + std::to_string(transport::kMaxExactJacobianNodes) +
           " nodes (psd.nodes = " + std::to_string(nodes_) + ")";
  if (!flow_->differentiable()) return "flow model '" + scene_.flow.type + "' gives no derivatives";
  return {};
}

std::string ChuteModel::jacobian_name() const {
  return scene_.numerics.jacobian == "exact" && exact_jacobian_unavailable().empty()
             ? "exact"
             : "difference quotients";
}

void ChuteModel::jacobian(std::span<const double> y, bool all_terms,
                          integrators::JacobianMatrix& out) const {
  update_flow(y);
  for (int c = 0; c < cells_; ++c) cell_mean_diameter(static_cast<std::size_t>(c), y, &free_m0_[c]);
  ChainedSink sink(out, *flow_, y, stride_, nodes_, mean_diameter_, free_m0_);
  const transport::FlowFields flow{
      velocity_x_, {}, shear_rate_, pressure_, flow_->face_shear_rates()};
  if (all_terms) transport_->add_advection_jacobian(y, flow, sink);
  transport_->add_diffusion_and_sources_jacobian(y, flow, sink);
  flow_->add_jacobian(y, mean_diameter_, sink);
}

}  // namespace polyseg::model
