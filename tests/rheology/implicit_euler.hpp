#pragma once
// Test-only time stepping of du/dt = F(u) for the momentum operator: backward Euler with a
// Newton iteration on a finite-difference tridiagonal Jacobian (independent of the
// operator's analytic Jacobian and of integrators/). With a growing step it doubles as a
// pseudo-transient continuation to the steady state F(u) = 0.
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "polyseg/rheology/momentum.hpp"

namespace polyseg::rheology::testing {

class ImplicitEuler {
 public:
  ImplicitEuler(const MomentumOperator& op, std::vector<double> mean_diameter)
      : op_(op), diameter_(std::move(mean_diameter)) {}

  std::vector<double> rhs(std::span<const double> u) const {
    std::vector<double> f(u.size(), 0.0);
    if (!op_.add_rhs(u, 1, 0, diameter_, f).ok()) std::fill(f.begin(), f.end(), NAN);
    return f;
  }

  static double max_norm(std::span<const double> v) {
    double m = 0.0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
  }

  /// Central-difference Jacobian of F, three colours (F_j depends on u_{j-1..j+1}).
  void jacobian(std::span<const double> u, std::vector<double>& lower, std::vector<double>& diag,
                std::vector<double>& upper) const {
    const int n = static_cast<int>(u.size());
    const double gamma_r = op_.regularisation_shear_rate(), dz = op_.column().cell_size();
    lower.assign(n, 0.0);
    diag.assign(n, 0.0);
    upper.assign(n, 0.0);
    std::vector<double> plus(u.begin(), u.end()), minus(u.begin(), u.end()), step(n);
    for (int colour = 0; colour < 3; ++colour) {
      for (int k = colour; k < n; k += 3) {
        step[k] = 1e-6 * std::abs(u[k]) + 1e-3 * gamma_r * dz;
        plus[k] = u[k] + step[k];
        minus[k] = u[k] - step[k];
      }
      const std::vector<double> f_plus = rhs(plus), f_minus = rhs(minus);
      for (int j = 0; j < n; ++j) {
        for (int k = std::max(0, j - 1); k <= std::min(n - 1, j + 1); ++k) {
          if (k % 3 != colour) continue;
          const double derivative = (f_plus[j] - f_minus[j]) / (2 * step[k]);
          (k == j ? diag : k < j ? lower : upper)[j] = derivative;
        }
      }
      for (int k = colour; k < n; k += 3) plus[k] = minus[k] = u[k];
    }
  }

  /// One backward-Euler step of size dt in place; false (u unchanged) if Newton fails.
  bool step(std::vector<double>& u, double dt) {
    const std::vector<double> start = u;
    std::vector<double> trial = u, lower, diag, upper;
    for (int iteration = 0; iteration < 40; ++iteration) {
      const std::vector<double> f = rhs(trial);
      std::vector<double> residual(u.size());
      for (std::size_t j = 0; j < u.size(); ++j) residual[j] = -(trial[j] - start[j] - dt * f[j]);
      if (!std::isfinite(max_norm(residual))) return false;
      jacobian(trial, lower, diag, upper);
      for (std::size_t j = 0; j < u.size(); ++j) {
        lower[j] *= -dt;
        upper[j] *= -dt;
        diag[j] = 1.0 - dt * diag[j];
      }
      solve_tridiagonal(lower, diag, upper, residual);
      for (std::size_t j = 0; j < u.size(); ++j) trial[j] += residual[j];
      ++newton_iterations_;
      if (max_norm(residual) <= 1e-12 * max_norm(trial) + 1e-14) {
        u = trial;
        return true;
      }
    }
    return false;
  }

  /// Advances by dt, splitting the step in halves where Newton fails (up to 2^12 pieces).
  bool advance(std::vector<double>& u, double dt, int depth = 0) {
    if (step(u, dt)) return true;
    if (depth == 12) return false;
    return advance(u, 0.5 * dt, depth + 1) && advance(u, 0.5 * dt, depth + 1);
  }

  /// Pseudo-time continuation from u to max |F(u)| <= tolerance [m/s^2]; false on stall.
  bool solve_steady(std::vector<double>& u, double tolerance) {
    double dt = 1e-4;
    for (int attempt = 0; attempt < 400; ++attempt) {
      if (max_norm(rhs(u)) <= tolerance) return true;
      if (step(u, dt)) {
        dt = std::min(2.0 * dt, 1e9);
      } else {
        dt *= 0.25;
      }
    }
    return false;
  }

  int newton_iterations() const { return newton_iterations_; }

  /// Thomas algorithm; rhs is overwritten by the solution.
  static void solve_tridiagonal(std::vector<double> lower, std::vector<double> diag,
                                const std::vector<double>& upper, std::vector<double>& rhs) {
    const std::size_t n = rhs.size();
    for (std::size_t j = 1; j < n; ++j) {
      const double factor = lower[j] / diag[j - 1];
      diag[j] -= factor * upper[j - 1];
      rhs[j] -= factor * rhs[j - 1];
    }
    rhs[n - 1] /= diag[n - 1];
    for (std::size_t j = n - 1; j-- > 0;) rhs[j] = (rhs[j] - upper[j] * rhs[j + 1]) / diag[j];
  }

 private:
  const MomentumOperator& op_;
  std::vector<double> diameter_;
  int newton_iterations_ = 0;
};

}  // namespace polyseg::rheology::testing
