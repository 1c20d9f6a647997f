// DqmomSolver::derivatives: Eq. 5.20 differentiated (dqmom.hpp).
//
// For polynomials p of degree < 2n, Eq. 5.20 reads sum_a p(xi_a) c^phi_a + p'(xi_a) w_a =
// sum_a p''(xi_a) chi_a with w_a = c^sigma_a - xi_a c^phi_a, so any polynomial basis gives the
// same sources. In eta = (xi - centre) / half with p = eta^k, k = 0..2n-1, the system is
//   A(eta) u = b(eta, chi^),  A[k][a] = eta_a^k,  A[k][n + a] = k eta_a^(k-1),
//   u = (c^phi, w / half),  b_k = sum_a k (k - 1) eta_a^(k-2) chi^_a,  chi^ = chi / half^2,
// with centre and half held fixed (the solution does not depend on them). Differentiating,
// A du/d eta_b = d b/d eta_b - (d A/d eta_b) u and A du/d chi^_b = d b/d chi^_b.
#include <Eigen/LU>

#include "polyseg/pbe/dqmom.hpp"

namespace polyseg::pbe {

namespace {

/// eta^p for integer p >= 0, 0 for p < 0 (the factor k (k - 1) ... vanishes there).
double power(double eta, int p) {
  if (p < 0) return 0.0;
  double r = 1.0;
  for (int i = 0; i < p; ++i) r *= eta;
  return r;
}

void clear(DqmomDerivatives& out, int n) {
  for (int a = 0; a < n; ++a)
    for (int j = 0; j < 2 * n; ++j) out.phi[a][j] = out.sigma[a][j] = 0.0;
}

}  // namespace

DqmomSolver& DqmomSolver::derivatives(std::span<const double> weights,
                                      std::span<const double> nodes, std::span<const double> chi,
                                      DqmomDerivatives& out) {
  compute(weights, nodes, chi);
  const int n = size();
  clear(out, n);
  if (light_nodes_ > 0 || n < 2) return *this;
  if (status_ == DqmomStatus::merged) {
    // Linear in chi for the clusters found: the columns are the sources of unit chi.
    NodeVector unit = NodeVector::Zero(n);
    for (int b = 0; b < n; ++b) {
      unit.setZero();
      unit[b] = 1.0;
      compute(weights, nodes, {unit.data(), static_cast<std::size_t>(n)});
      for (int a = 0; a < n; ++a) {
        out.phi[a][n + b] = c_phi_.view()[a];
        out.sigma[a][n + b] = c_sigma_.view()[a];
      }
    }
    compute(weights, nodes, chi);  // leaves the object as compute() of the real input
    return *this;
  }
  if (status_ != DqmomStatus::solved) return *this;

  double low = nodes[0], high = nodes[0];
  for (int a = 1; a < n; ++a) {
    low = std::min(low, nodes[a]);
    high = std::max(high, nodes[a]);
  }
  const double centre = 0.5 * (low + high);
  const double half = 0.5 * (high - low);
  NodeVector eta(n), chi_hat(n), c_phi(n), w_hat(n);
  for (int a = 0; a < n; ++a) {
    eta[a] = (nodes[a] - centre) / half;
    chi_hat[a] = chi[a] / (half * half);
    c_phi[a] = c_phi_.view()[a];
    w_hat[a] = (c_sigma_.view()[a] - nodes[a] * c_phi[a]) / half;
  }
  const int m = 2 * n;
  SystemMatrix A(m, m);
  for (int k = 0; k < m; ++k)
    for (int a = 0; a < n; ++a) {
      A(k, a) = power(eta[a], k);
      A(k, n + a) = k * power(eta[a], k - 1);
    }
  const Eigen::PartialPivLU<SystemMatrix> lu(A);
  SystemMatrix rhs(m, m);  // columns: d/d eta_b (b < n), d/d chi^_b
  for (int b = 0; b < n; ++b)
    for (int k = 0; k < m; ++k) {
      const double kk = static_cast<double>(k);
      rhs(k, b) =
          kk * (kk - 1) * (kk - 2) * power(eta[b], k - 3) * chi_hat[b] -
          (kk * power(eta[b], k - 1) * c_phi[b] + kk * (kk - 1) * power(eta[b], k - 2) * w_hat[b]);
      rhs(k, n + b) = kk * (kk - 1) * power(eta[b], k - 2);
    }
  const SystemMatrix du = lu.solve(rhs);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      // u = (c^phi, w / half): back to xi (d/d xi = d/d eta / half) and chi (chi^ = chi/half^2).
      const double dphi_dxi = du(a, b) / half;
      const double dw_dxi = du(n + a, b);
      const double dphi_dchi = du(a, n + b) / (half * half);
      const double dw_dchi = du(n + a, n + b) / half;
      out.phi[a][b] = dphi_dxi;
      out.phi[a][n + b] = dphi_dchi;
      // c^sigma_a = w_a + xi_a c^phi_a.
      out.sigma[a][b] = dw_dxi + nodes[a] * dphi_dxi + (a == b ? c_phi[a] : 0.0);
      out.sigma[a][n + b] = dw_dchi + nodes[a] * dphi_dchi;
    }
  return *this;
}

}  // namespace polyseg::pbe
