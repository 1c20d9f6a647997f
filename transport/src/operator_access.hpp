#pragma once
// Small helpers shared by the TransportOperator source files (private).
#include <span>

#include "polyseg/transport/transport_operator.hpp"

namespace polyseg::transport::detail {

/// Mean of a per-cell field over the two cells of a face (empty field = 0).
inline double face_mean(std::span<const double> field, std::size_t left, std::size_t right) {
  return field.empty() ? 0.0 : 0.5 * (field[left] + field[right]);
}

/// Cell value of a per-cell field (empty field = 0).
inline double cell_value(std::span<const double> field, std::size_t cell) {
  return field.empty() ? 0.0 : field[cell];
}

}  // namespace polyseg::transport::detail
