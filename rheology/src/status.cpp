#include "polyseg/rheology/status.hpp"

namespace polyseg::rheology {

const char* to_string(ColumnStatus::Code code) {
  switch (code) {
    case ColumnStatus::Code::ok:
      return "ok";
    case ColumnStatus::Code::invalid_diameter:
      return "invalid_diameter";
    case ColumnStatus::Code::non_finite_velocity:
      return "non_finite_velocity";
  }
  return "unknown";
}

}  // namespace polyseg::rheology
