#include "polyseg/transport/state.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace polyseg::transport {

StateLayout StateLayout::packed(int nodes) {
  const auto n = static_cast<std::size_t>(nodes);
  return StateLayout{2 * n, 0, n};
}

void StateLayout::validate(int nodes) const {
  const auto n = static_cast<std::size_t>(nodes);
  const auto fits = [&](std::size_t offset) { return offset + n <= cell_stride; };
  const bool disjoint = offset_phi + n <= offset_sigma || offset_sigma + n <= offset_phi;
  if (!fits(offset_phi) || !fits(offset_sigma) || !disjoint) {
    throw std::invalid_argument(
        "StateLayout: cell_stride = " + std::to_string(cell_stride) + ", offset_phi = " +
        std::to_string(offset_phi) + ", offset_sigma = " + std::to_string(offset_sigma) +
        " cannot hold " + std::to_string(nodes) +
        " weights and weighted nodes; both blocks of n entries must lie in [0, cell_stride) "
        "without overlapping");
  }
}

void PhysicalConstants::validate(int nodes) const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("PhysicalConstants: " + what);
  };
  if (!(gravity >= 0.0) || !std::isfinite(gravity))
    fail("gravity = " + std::to_string(gravity) + " m/s^2; must be finite and >= 0");
  if (!(std::abs(inclination) < std::numbers::pi / 2))
    fail("inclination = " + std::to_string(inclination) + " rad; must lie in (-pi/2, pi/2)");
  if (!(intrinsic_density > 0.0) || !std::isfinite(intrinsic_density))
    fail("intrinsic_density = " + std::to_string(intrinsic_density) +
         " kg/m^3; must be finite and > 0");
  if (!(solid_fraction > 0.0 && solid_fraction <= 1.0))
    fail("solid_fraction = " + std::to_string(solid_fraction) + "; must lie in (0, 1]");
  if (!node_densities.empty()) {
    if (node_densities.size() != static_cast<std::size_t>(nodes))
      fail("node_densities has " + std::to_string(node_densities.size()) +
           " entries; must be empty or one per node (" + std::to_string(nodes) + ")");
    for (double rho : node_densities)
      if (!(rho > 0.0) || !std::isfinite(rho))
        fail("node_densities entry " + std::to_string(rho) + " kg/m^3; must be finite and > 0");
  }
}

}  // namespace polyseg::transport
