// Golub-Welsch: Gauss nodes and weights from the Jacobi matrix of the recurrence.
//
// The hot path (JacobiEigenPath::fast): n = 2 in closed form; n = 3, 4 by bracketed root
// finding on the characteristic polynomial (few_node_gauss.cpp), which certifies its result
// and otherwise hands over to QL; n >= 5 the implicit QL iteration with Wilkinson shifts
// (EISPACK imtql2, as in Golub & Welsch 1969) rotating only the first row of the eigenvector
// matrix: O(n) work per rotation instead of O(n^2) for Eigen's
// SelfAdjointEigenSolver::computeFromTridiagonal, which stays as the reference path
// (JacobiEigenPath::eigen); the tests check the paths against each other and against a
// long-double solve. (Forward Christoffel-number weights after a square-root-free QL lose all
// accuracy when an off-diagonal b_k is tiny; few_node_gauss uses the twisted form instead.)
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <utility>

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

/// Implicit QL with Wilkinson shifts (EISPACK imtql2) on diag d and off-diagonal e (e[i]
/// couples i and i + 1), applying each rotation only to the first row z of the eigenvector
/// matrix, which is all the weights need.
bool first_row_ql_gauss(const double* a, const double* b, int n, double* nodes, double* weights) {
  double d[kMaxNodes], e[kMaxNodes], z[kMaxNodes];
  for (int i = 0; i < n; ++i) {
    d[i] = a[i];
    e[i] = i + 1 < n ? std::sqrt(b[i + 1]) : 0.0;
    z[i] = i == 0 ? 1.0 : 0.0;
  }
  constexpr double epsilon = std::numeric_limits<double>::epsilon();
  const int max_iterations = 30 * n;
  for (int l = 0; l < n; ++l) {
    int iterations = 0;
    while (true) {
      int m = l;
      for (; m < n - 1; ++m)
        if (std::abs(e[m]) <= epsilon * (std::abs(d[m]) + std::abs(d[m + 1]))) break;
      if (m == l) break;
      if (++iterations > max_iterations) return false;
      // Wilkinson shift from the leading 2 x 2 block.
      double g = (d[l + 1] - d[l]) / (2.0 * e[l]);
      double r = std::sqrt(g * g + 1.0);
      g = d[m] - d[l] + e[l] / (g + std::copysign(r, g));
      double s = 1.0, c = 1.0, p = 0.0;
      int i = m - 1;
      bool underflow = false;
      for (; i >= l; --i) {
        const double f = s * e[i];
        const double h = c * e[i];
        r = std::sqrt(f * f + g * g);
        e[i + 1] = r;
        if (r == 0.0) {
          d[i + 1] -= p;
          e[m] = 0.0;
          underflow = true;
          break;
        }
        const double inv_r = 1.0 / r;
        s = f * inv_r;
        c = g * inv_r;
        g = d[i + 1] - p;
        r = (d[i] - g) * s + 2.0 * c * h;
        p = s * r;
        d[i + 1] = g + p;
        g = c * r - h;
        const double zi1 = z[i + 1];
        z[i + 1] = s * z[i] + c * zi1;
        z[i] = c * z[i] - s * zi1;
      }
      if (underflow) continue;
      d[l] -= p;
      e[l] = g;
      e[m] = 0.0;
    }
  }
  // Insertion sort ascending (n is small).
  for (int i = 0; i < n; ++i) {
    nodes[i] = d[i];
    weights[i] = z[i] * z[i];
    for (int j = i; j > 0 && nodes[j - 1] > nodes[j]; --j) {
      std::swap(nodes[j - 1], nodes[j]);
      std::swap(weights[j - 1], weights[j]);
    }
  }
  return true;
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
  if (path == JacobiEigenPath::fast && n <= 4 && few_node_gauss(a, b, n, nodes, weights))
    return true;
  return first_row_ql_gauss(a, b, n, nodes, weights);
}

}  // namespace polyseg::pbe::detail
