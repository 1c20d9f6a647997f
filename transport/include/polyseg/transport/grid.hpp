#pragma once
// Structured 2D finite-volume grid of the chute: x along the slope (periodic), z normal to
// the bed (z = 0 the base, z = lz the free surface; both walls carry no flux).
//
// Uniform cells of size dx = lx/nx, dz = lz/nz. Cell (ix, jz) has index c = ix * nz + jz:
// z runs fastest, so for nx = 1 the cells are the z column in order from the base.
// Faces: z-face (ix, j) for j = 0..nz lies between cells j-1 and j (j = 0 and j = nz are
// the walls); x-face (i, jz) lies between cells i-1 and i (periodic: face 0 joins nx-1, 0).
#include <cstddef>

namespace polyseg::transport {

class Grid {
 public:
  /// Throws std::invalid_argument naming the argument unless nx, nz >= 1 and lx, lz > 0
  /// (finite).
  Grid(int nx, int nz, double lx, double lz);

  int nx() const { return nx_; }
  int nz() const { return nz_; }
  double lx() const { return lx_; }
  double lz() const { return lz_; }
  double dx() const { return lx_ / nx_; }
  double dz() const { return lz_ / nz_; }
  std::size_t cells() const { return static_cast<std::size_t>(nx_) * nz_; }
  std::size_t index(int ix, int jz) const { return static_cast<std::size_t>(ix) * nz_ + jz; }
  double x_centre(int ix) const { return (ix + 0.5) * dx(); }
  double z_centre(int jz) const { return (jz + 0.5) * dz(); }

 private:
  int nx_, nz_;
  double lx_, lz_;
};

}  // namespace polyseg::transport
