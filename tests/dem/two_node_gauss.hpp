#pragma once
// Independent reference for the tests: the two-node Gauss quadrature of moments M0..M3 from
// the monic orthogonal polynomial p2(x) = x^2 + c1 x + c0, whose coefficients solve the
// Hankel system [M0 M1; M1 M2] (c0, c1) = -(M2, M3); its roots are the nodes, and the weights
// solve w1 + w2 = M0, w1 x1 + w2 x2 = M1.
#include <array>
#include <cmath>

namespace polyseg::dem::testing {

struct TwoNodes {
  std::array<double, 2> nodes, weights;
};

inline TwoNodes two_node_gauss(double m0, double m1, double m2, double m3) {
  const double det = m0 * m2 - m1 * m1;
  const double c0 = (-m2 * m2 + m1 * m3) / det;
  const double c1 = (-m0 * m3 + m1 * m2) / det;
  const double root = std::sqrt(c1 * c1 - 4.0 * c0);
  const double x1 = 0.5 * (-c1 - root), x2 = 0.5 * (-c1 + root);
  const double w2 = (m1 - m0 * x1) / (x2 - x1);
  return {{x1, x2}, {m0 - w2, w2}};
}

}  // namespace polyseg::dem::testing
