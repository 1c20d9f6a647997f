#pragma once
// Test problems with exact solutions for the integrator tests.
#include <cmath>
#include <numbers>
#include <vector>

#include "polyseg/integrators/integrator.hpp"

namespace polyseg::integrators::testing {

/// y' = -a y (explicit_part) - b y (implicit_part): y(t) = y0 exp(-(a + b) t).
inline OdeSystem split_decay(double a, double b) {
  OdeSystem system;
  system.size = 1;
  system.explicit_part = [a](double, std::span<const double> y, std::span<double> f) {
    f[0] = -a * y[0];
  };
  system.implicit_part = [b](double, std::span<const double> y, std::span<double> f) {
    f[0] = -b * y[0];
  };
  return system;
}

/// Discrete 1D diffusion with homogeneous Dirichlet ends on N interior points, rate
/// kappa = D/h^2: (L y)_j = kappa (y_{j-1} - 2 y_j + y_{j+1}). Its eigenvectors are
/// v_j = sin(pi m (j+1) / (N+1)) with eigenvalues -4 kappa sin^2(pi m / (2 (N+1))).
struct DiffusionProblem {
  int points = 40;
  double kappa = 1.0;
  int mode = 1;

  double eigenvalue() const {
    const double s = std::sin(std::numbers::pi * mode / (2.0 * (points + 1)));
    return -4.0 * kappa * s * s;
  }
  std::vector<double> eigenvector() const {
    std::vector<double> v(points);
    for (int j = 0; j < points; ++j)
      v[j] = std::sin(std::numbers::pi * mode * (j + 1) / (points + 1));
    return v;
  }
  Rhs laplacian() const {
    const double k = kappa;
    return [k](double, std::span<const double> y, std::span<double> f) {
      const std::size_t n = y.size();
      for (std::size_t j = 0; j < n; ++j) {
        const double left = j > 0 ? y[j - 1] : 0.0;
        const double right = j + 1 < n ? y[j + 1] : 0.0;
        f[j] = k * (left - 2.0 * y[j] + right);
      }
    };
  }
  /// The tridiagonal system y' = kappa L y, as the stiff (implicit) part.
  OdeSystem system() const {
    OdeSystem s;
    s.size = static_cast<std::size_t>(points);
    s.implicit_part = laplacian();
    s.lower_bandwidth = 1;
    s.upper_bandwidth = 1;
    return s;
  }
};

/// Amplitude c(t) of c' = lambda c + cos t, c(0) = c0 (the IMEX forcing problem).
inline double forced_amplitude(double lambda, double c0, double t) {
  const double beta = 1.0 / (1.0 + lambda * lambda);
  const double alpha = -lambda * beta;
  return (c0 - alpha) * std::exp(lambda * t) + alpha * std::cos(t) + beta * std::sin(t);
}

}  // namespace polyseg::integrators::testing
