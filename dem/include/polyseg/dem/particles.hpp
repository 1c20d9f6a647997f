#pragma once
// One snapshot of DEM particle data as structure-of-arrays, SI units (m, m/s).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace polyseg::dem {

/// Axis-aligned simulation box; `known` is false for inputs without box information (CSV).
struct Box {
  std::array<double, 3> lower{0.0, 0.0, 0.0};
  std::array<double, 3> upper{0.0, 0.0, 0.0};
  bool known = false;
  double length(int axis) const { return upper[axis] - lower[axis]; }
};

struct ParticleFrame {
  std::int64_t timestep = 0;  ///< LIGGGHTS step counter (0 for CSV input)
  double time = 0.0;          ///< s; set by the caller from the step and the time step
  Box box;
  std::vector<std::int64_t> id;
  std::vector<int> type;  ///< atom type; 0 when the input has no type column
  std::vector<double> diameter, x, y, z, vx, vy, vz;

  std::size_t size() const { return diameter.size(); }
  void reserve(std::size_t n);
};

}  // namespace polyseg::dem
