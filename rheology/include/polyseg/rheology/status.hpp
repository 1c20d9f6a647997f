#pragma once
// Status returned by the per-column operators (fully developed flow, momentum operator).
//
// These run inside right-hand-side evaluations, where a bad value (a non-positive mean
// diameter from the transport, a non-finite velocity from a failed trial step) must not throw:
// the caller (an ODE right-hand side) turns it into a recoverable failure so the integrator
// can retry with a smaller step. `cell` is the first offending cell.
namespace polyseg::rheology {

struct ColumnStatus {
  enum class Code { ok, invalid_diameter, non_finite_velocity };
  Code code = Code::ok;
  int cell = -1;

  [[nodiscard]] bool ok() const { return code == Code::ok; }
};

/// Human-readable name of a status code ("ok", "invalid_diameter", "non_finite_velocity").
const char* to_string(ColumnStatus::Code code);

}  // namespace polyseg::rheology
