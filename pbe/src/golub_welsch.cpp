// Golub-Welsch: Gauss nodes and weights from the Jacobi matrix of the recurrence.
//
// The hot path (JacobiEigenPath::fast) needs neither eigenvectors nor square roots: the
// nodes come from the rational QL iteration on the squared off-diagonal (tqlrat), the
// weights, the squared first eigenvector components, from the Christoffel numbers of the
// recurrence. Eigen's SelfAdjointEigenSolver::computeFromTridiagonal with eigenvectors stays
// as the reference path (JacobiEigenPath::eigen); the tests check the two against each other.
// Measured (n = 4): the fast path is 3x faster than a first-row-only implicit QL and 6x
// faster than the Eigen solver.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "moment_space.hpp"

namespace polyseg::pbe::detail {

namespace {

using JacobiMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxNodes, kMaxNodes>;
using JacobiSolver = Eigen::SelfAdjointEigenSolver<JacobiMatrix>;

/// Eigenpairs of [[a0, e], [e, a1]], e = sqrt(b1) > 0, in closed form. With d = (a0 - a1) / 2
/// and r = sqrt(d^2 + e^2): nodes t -+ r, first eigenvector components squared (r -+ d) /
/// (2 r), written without cancellation by (r - |d|)(r + |d|) = e^2.
void two_node_gauss(double a0, double a1, double b1, double* nodes, double* weights) {
  const double mid = 0.5 * (a0 + a1);
  const double d = 0.5 * (a0 - a1);
  const double r = std::sqrt(d * d + b1);  // scaled coordinates: no overflow
  nodes[0] = mid - r;
  nodes[1] = mid + r;
  const double sum = r + std::abs(d);
  const double inverse = 1.0 / (2.0 * r * sum);  // one division on the latency chain
  const double large = sum * sum * inverse;
  const double small = b1 * inverse;
  weights[0] = d >= 0.0 ? small : large;
  weights[1] = d >= 0.0 ? large : small;
}

bool eigen_solver_gauss(const double* a, const double* b, int n, double* nodes, double* weights) {
  JacobiSolver::RealVectorType diagonal(n);
  Eigen::Tridiagonalization<JacobiMatrix>::SubDiagonalType offdiagonal(n - 1);
  for (int k = 0; k < n; ++k) diagonal[k] = a[k];
  for (int k = 1; k < n; ++k) offdiagonal[k - 1] = std::sqrt(b[k]);
  JacobiSolver solver;
  solver.computeFromTridiagonal(diagonal, offdiagonal, Eigen::ComputeEigenvectors);
  if (solver.info() != Eigen::Success) return false;
  for (int k = 0; k < n; ++k) {
    nodes[k] = solver.eigenvalues()[k];
    const double first = solver.eigenvectors()(0, k);
    weights[k] = first * first;
  }
  return true;
}

/// Eigenvalues by the rational QL iteration (EISPACK tqlrat, Reinsch 1973), which works on the
/// squared off-diagonal b_k directly and needs no square root per rotation; ascending.
bool rational_ql_nodes(const double* a, const double* b, int n, double* d) {
  double e2[kMaxNodes];
  for (int i = 0; i < n; ++i) {
    d[i] = a[i];
    e2[i] = i + 1 < n ? b[i + 1] : 0.0;
  }
  constexpr double epsilon = std::numeric_limits<double>::epsilon();
  double f = 0.0, t = 0.0, tiny = 0.0, tiny2 = 0.0;
  for (int l = 0; l < n; ++l) {
    const double h0 = std::abs(d[l]) + std::sqrt(e2[l]);
    if (t < h0) {
      t = h0;
      tiny = epsilon * t;
      tiny2 = tiny * tiny;
    }
    int m = l;
    while (m < n - 1 && e2[m] > tiny2) ++m;
    if (m != l) {
      for (int iteration = 0;; ++iteration) {
        if (iteration == 30 * n) return false;
        // Shift from the leading 2 x 2 block.
        double s = std::sqrt(e2[l]);
        double g = d[l];
        double p = (d[l + 1] - g) / (2.0 * s);
        double r = std::sqrt(p * p + 1.0);
        d[l] = s / (p + std::copysign(r, p));
        double h = g - d[l];
        for (int i = l + 1; i < n; ++i) d[i] -= h;
        f += h;
        // Rational QL transformation.
        g = d[m];
        if (g == 0.0) g = tiny;
        h = g;
        s = 0.0;
        for (int i = m - 1; i >= l; --i) {
          p = g * h;
          r = p + e2[i];
          const double inv_r = 1.0 / r;
          e2[i + 1] = s * r;
          s = e2[i] * inv_r;
          d[i + 1] = h + s * (h + d[i]);
          g = d[i] - e2[i] / g;
          if (g == 0.0) g = tiny;
          h = g * p * inv_r;
        }
        e2[l] = s * g;
        d[l] = h;
        // Converged when the new squared off-diagonal is negligible (underflow-safe test).
        if (h == 0.0 || std::abs(e2[l]) <= std::abs(tiny2 / h)) break;
        e2[l] *= h;
        if (e2[l] == 0.0) break;
      }
    }
    const double eigenvalue = d[l] + f;
    int i = l;
    for (; i > 0 && eigenvalue < d[i - 1]; --i) d[i] = d[i - 1];
    d[i] = eigenvalue;
  }
  return true;
}

/// Christoffel numbers: w(x) = 1 / sum_{k<n} p_k(x)^2 / (b_1 ... b_k) for the monic
/// orthogonal polynomials p_k of the recurrence (equal to the squared first eigenvector
/// components of the Jacobi matrix).
void christoffel_weights(const double* a, const double* b, int n, const double* nodes,
                         double* weights) {
  double inv_norms[kMaxNodes];  // 1 / (b_1 ... b_k)
  inv_norms[0] = 1.0;
  for (int k = 1; k < n; ++k) inv_norms[k] = inv_norms[k - 1] / b[k];
  for (int node = 0; node < n; ++node) {
    const double x = nodes[node];
    double previous = 0.0, current = 1.0, sum = 1.0;
    for (int k = 0; k + 1 < n; ++k) {
      const double next = (x - a[k]) * current - b[k] * previous;
      previous = current;
      current = next;
      sum += next * next * inv_norms[k + 1];
    }
    weights[node] = 1.0 / sum;
  }
}

}  // namespace

bool gauss_from_jacobi(const double* a, const double* b, int n, double* nodes, double* weights,
                       JacobiEigenPath path) {
  if (n == 1) {
    nodes[0] = a[0];
    weights[0] = 1.0;
    return true;
  }
  if (path == JacobiEigenPath::eigen) return eigen_solver_gauss(a, b, n, nodes, weights);
  if (n == 2) {
    two_node_gauss(a[0], a[1], b[1], nodes, weights);
    return true;
  }
  if (!rational_ql_nodes(a, b, n, nodes)) return false;
  christoffel_weights(a, b, n, nodes, weights);
  return true;
}

}  // namespace polyseg::pbe::detail
