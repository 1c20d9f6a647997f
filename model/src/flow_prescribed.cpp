// Flow model "prescribed": a constant shear rate gamma_dot (flow.shear_rate), u = gamma_dot z;
// no flow solve and no mu(I) (the test bed of the transport and the closures).
#include "flow_plugins.hpp"

namespace polyseg::model::detail {
namespace {

class PrescribedFlow final : public FlowModel {
 public:
  explicit PrescribedFlow(const FlowSetup& setup)
      : shear_rate_(setup.scene.flow.prescribed_shear_rate),
        cells_z_(setup.scene.geometry.cells_z),
        depth_(setup.scene.geometry.depth) {}

  const FlowModelInfo& info() const override { return prescribed_flow_info(); }
  bool differentiable() const override { return true; }  // the shear rate is a constant

  void update(std::span<const double>, std::span<const double>, std::span<double> shear_rate,
              std::span<double> velocity) override {
    for (std::size_t c = 0; c < shear_rate.size(); ++c) {
      shear_rate[c] = shear_rate_;
      velocity[c] = shear_rate_ * (static_cast<int>(c) % cells_z_ + 0.5) * depth_ / cells_z_;
    }
  }

 private:
  double shear_rate_;
  int cells_z_;
  double depth_;
};

}  // namespace

const FlowModelInfo& prescribed_flow_info() {
  static const FlowModelInfo info{"prescribed",
                                  "constant shear rate flow.shear_rate [1/s], u = gamma_dot z; "
                                  "no flow solve",
                                  0,
                                  false,
                                  false,
                                  0};
  return info;
}

std::unique_ptr<FlowModel> make_prescribed_flow(const FlowSetup& setup) {
  return std::make_unique<PrescribedFlow>(setup);
}

}  // namespace polyseg::model::detail
