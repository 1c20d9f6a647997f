// Accuracy of the moment inversions vs the number of nodes (the table in docs/pbe.md).
//
// For each distribution the exact moments are rounded once to double and inverted by each
// method; nodes and weights are compared with the Gauss quadrature from the analytic
// three-term recurrence (Golub-Welsch in long double, tests/pbe/reference_quadrature.hpp).
// Error = max over nodes of |x - x_ref| / |x_ref| and |w - w_ref| / w_ref (for a node at
// zero, |x - x_ref| / sd). "floor" is Wheeler in long double on the same double moments:
// the error that the rounding of the moments alone causes (the conditioning floor).
// Run: build-pbe/bench/pbe/pbe_accuracy_table
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "polyseg/pbe/inversion.hpp"
#include "reference_quadrature.hpp"

namespace {

namespace ref = polyseg::pbe::reference;
using polyseg::pbe::InversionMethod;
using polyseg::pbe::InversionStatus;
using polyseg::pbe::QuadratureInverter;

struct Case {
  std::string name;
  std::function<std::vector<double>(int)> moments;
  std::function<ref::Recurrence(int)> recurrence;
  double sd;
};

double error(const ref::Quadrature& exact, const double* nodes, const double* weights, double sd) {
  double worst = 0.0;
  for (std::size_t a = 0; a < exact.nodes.size(); ++a) {
    const double x = exact.nodes[a];
    const double scale = std::abs(x) > 1e-12 * sd ? std::abs(x) : sd;
    worst = std::fmax(worst, std::abs(nodes[a] - x) / scale);
    worst = std::fmax(worst, std::abs(weights[a] - exact.weights[a]) / exact.weights[a]);
  }
  return worst;
}

/// Wheeler's algorithm in long double on the double moments, for the conditioning floor.
double floor_error(const std::vector<double>& m, int n, const ref::Quadrature& exact, double sd) {
  const int count = 2 * n;
  const long double mean = static_cast<long double>(m[1]) / m[0];
  std::vector<long double> eta(count);
  for (int k = 0; k < count; ++k) {
    long double sum = 0, binomial = 1;
    for (int j = 0; j <= k; ++j) {
      sum += binomial * static_cast<long double>(m[j]) * std::pow(-mean, k - j);
      binomial = binomial * (k - j) / (j + 1);
    }
    eta[k] = sum / m[0];
  }
  std::vector<long double> older(count, 0), previous(eta), current(count);
  ref::Recurrence r;
  r.a.push_back(eta[1]);
  r.b.push_back(0);
  for (int k = 1; k < n; ++k) {
    for (int l = k; l <= count - 1 - k; ++l)
      current[l] = previous[l + 1] - r.a[k - 1] * previous[l] - r.b[k - 1] * older[l];
    r.b.push_back(current[k] / previous[k - 1]);
    if (!(r.b.back() > 0)) return INFINITY;
    r.a.push_back(current[k + 1] / current[k] - previous[k] / previous[k - 1]);
    older = previous;
    previous = current;
  }
  for (auto& a : r.a) a += mean;
  auto q = ref::gauss(r);
  for (auto& w : q.weights) w *= m[0];
  return error(exact, q.nodes.data(), q.weights.data(), sd);
}

void print_cell(double e) {
  if (std::isinf(e))
    std::printf(" %8s", "fail");
  else
    std::printf(" %8.1e", e);
}

}  // namespace

int main() {
  const std::vector<Case> cases = {
      {"U(0,1)", [](int c) { return ref::beta_moments(1, 1, c); },
       [](int n) { return ref::beta_recurrence(1, 1, n); }, std::sqrt(1.0 / 12)},
      {"Exp(1)", [](int c) { return ref::gamma_moments(1, 1, c); },
       [](int n) { return ref::gamma_recurrence(1, 1, n); }, 1.0},
      {"Beta(2,5)", [](int c) { return ref::beta_moments(2, 5, c); },
       [](int n) { return ref::beta_recurrence(2, 5, n); }, std::sqrt(10.0 / 392)},
      {"N(0,1)", [](int c) { return ref::normal_moments(0, 1, c); },
       [](int n) { return ref::normal_recurrence(0, 1, n); }, 1.0},
      {"N(20,1)", [](int c) { return ref::normal_moments(20, 1, c); },
       [](int n) { return ref::normal_recurrence(20, 1, n); }, 1.0},
  };
  constexpr int kLargest = 10;
  std::printf("max relative node/weight error; 'fail' = status not success\n");
  std::printf("%-10s %-8s", "moments", "method");
  for (int n = 1; n <= kLargest; ++n) std::printf(" %8s", ("n=" + std::to_string(n)).c_str());
  std::printf("\n");
  for (const auto& c : cases) {
    for (int row = 0; row < 3; ++row) {
      const char* label = row == 0 ? "pd" : row == 1 ? "wheeler" : "floor";
      std::printf("%-10s %-8s", row == 0 ? c.name.c_str() : "", label);
      for (int n = 1; n <= kLargest; ++n) {
        const auto moments = c.moments(2 * n);
        const auto exact = ref::gauss(c.recurrence(n));
        if (row == 2) {
          print_cell(floor_error(moments, n, exact, c.sd));
          continue;
        }
        QuadratureInverter inverter(row == 0 ? InversionMethod::product_difference
                                             : InversionMethod::wheeler);
        inverter.compute(moments, n);
        if (inverter.info() != InversionStatus::success)
          print_cell(INFINITY);
        else
          print_cell(error(exact, inverter.nodes().data(), inverter.weights().data(), c.sd));
      }
      std::printf("\n");
    }
  }
  return 0;
}
