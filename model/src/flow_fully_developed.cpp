// Flow model "fully_developed": mu(I) = tan(theta) at every depth (thesis Eq. 2.23), the
// steady Bagnold profile of the local mean diameter M1/M0, integrated per column.
#include <algorithm>
#include <vector>

#include "flow_plugins.hpp"
#include "polyseg/model/scene_reader.hpp"
#include "polyseg/rheology/flow_regime.hpp"
#include "polyseg/rheology/fully_developed.hpp"

namespace polyseg::model::detail {
namespace {

class FullyDevelopedFlow final : public FlowModel {
 public:
  explicit FullyDevelopedFlow(const FlowSetup& setup)
      : column_(setup.column),
        mu_i_(setup.mu_i),
        cells_z_(setup.scene.geometry.cells_z),
        shear_rate_(static_cast<std::size_t>(setup.cells)),
        diameter_(static_cast<std::size_t>(setup.cells)) {}

  const FlowModelInfo& info() const override { return fully_developed_flow_info(); }

  void update(std::span<const double>, std::span<const double> mean_diameter,
              std::span<double> shear_rate, std::span<double> velocity) override {
    const auto count = static_cast<std::size_t>(cells_z_);
    for (std::size_t first = 0; first < shear_rate.size(); first += count)
      require_ok(rheology::fully_developed_flow(column_, mu_i_, mean_diameter.subspan(first, count),
                                                shear_rate.subspan(first, count),
                                                velocity.subspan(first, count)),
                 "fully developed flow");
    std::copy(shear_rate.begin(), shear_rate.end(), shear_rate_.begin());
    std::copy(mean_diameter.begin(), mean_diameter.end(), diameter_.begin());
  }

  // gamma_dot = I(tan theta) sqrt(p / rho*) / d of the cell's own M1/M0 (Eq. 2.23), so
  // d gamma_dot / d d = -gamma_dot / d; the velocity, an integral over the column, enters only
  // x faces, which the exact Jacobian does not cover.
  bool differentiable() const override { return true; }
  FieldGradient cell_shear_rate_gradient(std::span<const double>, int cell) const override {
    FieldGradient gradient;
    const auto c = static_cast<std::size_t>(cell);
    gradient.diameter_cell = c;
    gradient.diameter_value = -shear_rate_[c] / diameter_[c];
    return gradient;
  }

 private:
  rheology::ChuteColumn column_;
  rheology::MuIParameters mu_i_;
  int cells_z_;
  std::vector<double> shear_rate_, diameter_;  // of the last update
};

}  // namespace

const FlowModelInfo& fully_developed_flow_info() {
  static const FlowModelInfo info{
      "fully_developed",
      "steady mu(I) = tan(theta) at every depth (Bagnold profile of the local M1/M0, Eq. 2.23)",
      0,
      true,
      false,
      0};
  return info;
}

std::unique_ptr<FlowModel> make_fully_developed_flow(const FlowSetup& setup) {
  const rheology::FlowRegimeReport regime =
      rheology::classify_flow_regime(setup.column.inclination, setup.mu_i);
  if (regime.regime != rheology::FlowRegime::steady)
    throw SceneError(setup.scene.file.string() +
                     ": flow.type = \"fully_developed\" has no solution: " + regime.message +
                     " Use flow.type = \"transient\" to follow the flow.");
  return std::make_unique<FullyDevelopedFlow>(setup);
}

}  // namespace polyseg::model::detail
