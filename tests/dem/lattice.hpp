#pragma once
// Simple-cubic packings of equal spheres for the dem tests: exact solid fractions (pi/6 per
// lattice cell of side d) and known positions.
#include <functional>

#include "polyseg/dem/particles.hpp"

namespace polyseg::dem::testing {

/// nx * ny * nz spheres of diameter d, centres at ((i+1/2) d, (j+1/2) d, z0 + (k+1/2) d),
/// type `type`, v_x given by `vx(k)` for layer k; box [0, nx d] x [0, ny d] x [0, top].
inline void add_lattice(ParticleFrame& frame, int nx, int ny, int nz, double d, double z0, int type,
                        const std::function<double(int)>& vx) {
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        frame.id.push_back(static_cast<std::int64_t>(frame.size()) + 1);
        frame.type.push_back(type);
        frame.diameter.push_back(d);
        frame.x.push_back((i + 0.5) * d);
        frame.y.push_back((j + 0.5) * d);
        frame.z.push_back(z0 + (k + 0.5) * d);
        frame.vx.push_back(vx(k));
        frame.vy.push_back(0.0);
        frame.vz.push_back(0.0);
      }
  frame.box.known = true;
  frame.box.upper = {nx * d, ny * d, z0 + nz * d};
}

}  // namespace polyseg::dem::testing
