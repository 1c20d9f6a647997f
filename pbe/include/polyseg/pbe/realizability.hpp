#pragma once
// Realizability of a finite moment sequence M_0..M_{N-1}.
//
// A sequence is strictly realizable when it is the moment sequence of a measure with at
// least ceil(N/2) support points on the given support, on the boundary of moment space when
// the only measures that produce it have fewer points, and not realizable otherwise. The
// test runs the Chebyshev/Stieltjes recurrence on centred, scaled moments (real line: the
// recurrence coefficients b_k > 0; half line: the continued-fraction coefficients zeta_k > 0;
// interval [a, b]: the canonical moments p_k in (0, 1)). A coefficient within
// `boundary_tolerance` (relative) of its limit counts as on the boundary.
#include <span>
#include <string>

namespace polyseg::pbe {

struct Support {
  enum class Kind { real_line, half_line, interval };
  Kind kind = Kind::half_line;
  double lower = 0.0;  ///< interval only
  double upper = 1.0;  ///< interval only

  static Support real_line() { return {Kind::real_line, 0.0, 0.0}; }
  static Support half_line() { return {Kind::half_line, 0.0, 0.0}; }
  static Support interval(double a, double b) { return {Kind::interval, a, b}; }
};

enum class Realizability { interior, boundary, not_realizable };

struct RealizabilityReport {
  Realizability status = Realizability::not_realizable;
  /// Number of support points of the largest Gauss quadrature the moments determine exactly
  /// (= floor(N/2) when interior; fewer on the boundary or when not realizable).
  int support_points = 0;
  /// Index k of the first failing (or vanishing) coefficient, -1 when none failed.
  int failing_index = -1;
  /// Human-readable first failing condition, e.g. "zeta_3 = -1.2e-04 is not positive".
  std::string condition;
};

/// Throws InputError on NaN/Inf or fewer than 1 moment; never on non-realizable values.
RealizabilityReport check_realizability(std::span<const double> moments,
                                        Support support = Support::half_line(),
                                        double boundary_tolerance = 1e-10);

const char* to_string(Realizability status);

}  // namespace polyseg::pbe
