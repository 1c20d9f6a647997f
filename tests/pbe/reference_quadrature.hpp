#pragma once
// Reference Gauss quadratures of classical weight functions, computed independently of the
// library: Golub-Welsch in long double on the analytic three-term recurrence of the monic
// orthogonal polynomials (Gautschi 2004, Table 1.1). Used by the tests and the accuracy table.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

namespace polyseg::pbe::reference {

struct Quadrature {
  std::vector<double> nodes;    ///< ascending
  std::vector<double> weights;  ///< summing to one
};

/// Monic recurrence p_{k+1} = (x - a_k) p_k - b_k p_{k-1} of a probability measure.
struct Recurrence {
  std::vector<long double> a, b;  ///< a_0..a_{n-1}, b_0..b_{n-1} (b_0 unused)
};

/// Beta(alpha, beta) on [0, 1]: Jacobi polynomials with A = beta - 1, B = alpha - 1 on [-1, 1]
/// mapped by t = (x + 1) / 2. alpha = beta = 1 is U(0, 1) (Legendre).
inline Recurrence beta_recurrence(long double alpha, long double beta, int n) {
  const long double A = beta - 1, B = alpha - 1;
  Recurrence r;
  for (int k = 0; k < n; ++k) {
    const long double s = 2 * k + A + B;
    const long double x_a = k == 0 ? (B - A) / (A + B + 2) : (B * B - A * A) / (s * (s + 2));
    long double x_b = 0;
    if (k == 1)
      x_b = 4 * (1 + A) * (1 + B) / ((2 + A + B) * (2 + A + B) * (3 + A + B));
    else if (k > 1)
      x_b = 4 * k * (k + A) * (k + B) * (k + A + B) / (s * s * (s + 1) * (s - 1));
    r.a.push_back((1 + x_a) / 2);
    r.b.push_back(x_b / 4);
  }
  return r;
}

/// Gamma(shape, scale): generalised Laguerre with alpha = shape - 1, x = scale * t.
inline Recurrence gamma_recurrence(long double shape, long double scale, int n) {
  Recurrence r;
  for (int k = 0; k < n; ++k) {
    r.a.push_back(scale * (2 * k + shape));
    r.b.push_back(scale * scale * k * (k + shape - 1));
  }
  return r;
}

/// Normal(mean, sd): probabilists' Hermite polynomials.
inline Recurrence normal_recurrence(long double mean, long double sd, int n) {
  Recurrence r;
  for (int k = 0; k < n; ++k) {
    r.a.push_back(mean);
    r.b.push_back(sd * sd * k);
  }
  return r;
}

inline Quadrature gauss(const Recurrence& r) {
  using Matrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const int n = static_cast<int>(r.a.size());
  Matrix jacobi = Matrix::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    jacobi(k, k) = r.a[k];
    if (k > 0) jacobi(k, k - 1) = jacobi(k - 1, k) = std::sqrt(r.b[k]);
  }
  Eigen::SelfAdjointEigenSolver<Matrix> solver(jacobi);
  Quadrature q;
  for (int k = 0; k < n; ++k) {
    q.nodes.push_back(static_cast<double>(solver.eigenvalues()[k]));
    const long double first = solver.eigenvectors()(0, k);
    q.weights.push_back(static_cast<double>(first * first));
  }
  return q;
}

/// Exact moments M_0..M_{count-1} in long double, rounded once to double.
inline std::vector<double> beta_moments(long double alpha, long double beta, int count) {
  std::vector<double> m(count);
  long double value = 1;
  for (int k = 0; k < count; ++k) {
    m[k] = static_cast<double>(value);
    value *= (alpha + k) / (alpha + beta + k);
  }
  return m;
}

inline std::vector<double> gamma_moments(long double shape, long double scale, int count) {
  std::vector<double> m(count);
  long double value = 1;
  for (int k = 0; k < count; ++k) {
    m[k] = static_cast<double>(value);
    value *= scale * (shape + k);
  }
  return m;
}

inline std::vector<double> normal_moments(long double mean, long double sd, int count) {
  std::vector<long double> m(count, 1);
  for (int k = 1; k < count; ++k)
    m[k] = mean * m[k - 1] + (k >= 2 ? (k - 1) * sd * sd * m[k - 2] : 0);
  return std::vector<double>(m.begin(), m.end());
}

/// Raw moments M_0..M_{count-1} of a quadrature, summed in long double.
inline std::vector<double> moments_of(const Quadrature& q, int count) {
  std::vector<double> m(count);
  for (int k = 0; k < count; ++k) {
    long double sum = 0;
    for (std::size_t a = 0; a < q.nodes.size(); ++a)
      sum += q.weights[a] * std::pow(static_cast<long double>(q.nodes[a]), k);
    m[k] = static_cast<double>(sum);
  }
  return m;
}

}  // namespace polyseg::pbe::reference
