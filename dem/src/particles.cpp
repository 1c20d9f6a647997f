#include "polyseg/dem/particles.hpp"

namespace polyseg::dem {

void ParticleFrame::reserve(std::size_t n) {
  id.reserve(n);
  type.reserve(n);
  for (auto* column : {&diameter, &x, &y, &z, &vx, &vy, &vz}) column->reserve(n);
}

}  // namespace polyseg::dem
