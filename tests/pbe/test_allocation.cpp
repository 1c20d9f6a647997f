// The hot paths (QuadratureInverter::compute, DqmomSolver::compute) for n <= 8 allocate
// nothing: the global operator new/delete of this test binary count their calls.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "polyseg/pbe/dqmom.hpp"
#include "polyseg/pbe/inversion.hpp"
#include "polyseg/pbe/moments.hpp"
#include "polyseg/pbe/quadrature.hpp"

#include "counting_new.hpp"

namespace {

using namespace polyseg::pbe;

TEST(Allocation, TheCounterSeesAllocations) {
  const long before = allocations;
  auto* vector = new std::vector<double>(100);
  delete vector;
  EXPECT_GT(allocations - before, 0);
}

TEST(Allocation, InversionAllocatesNothing) {
  // Inputs prepared before counting: success, reduced and non-realizable paths.
  std::vector<std::vector<double>> inputs;
  for (int n = 1; n <= 8; ++n)
    inputs.push_back(distribution_moments({Distribution::Kind::gamma, 4.0, 0.25}, 2 * n));
  std::vector<double> monodisperse(16);
  moments_from_quadrature(std::vector<double>{1.0}, std::vector<double>{1.3}, monodisperse);
  const std::vector<double> not_realizable = {1.0, 1.0, 0.5, 0.2, 0.1, 0.1};
  const std::vector<double> invalid = {1.0, std::nan(""), 1.0, 1.0};
  for (InversionMethod method : {InversionMethod::wheeler, InversionMethod::product_difference}) {
    QuadratureInverter inverter(method);
    const long before = allocations;
    for (int n = 1; n <= 8; ++n) {
      inverter.compute(inputs[n - 1], n);
      EXPECT_EQ(inverter.info(), InversionStatus::success) << n;
      inverter.compute(monodisperse, n);
      inverter.compute(not_realizable, 3);
      inverter.compute(invalid, 2);
      inverter.compute(invalid, 20);
    }
    EXPECT_EQ(allocations - before, 0) << to_string(method);
  }
}

TEST(Allocation, DqmomSolveAllocatesNothing) {
  std::vector<std::vector<double>> weights, nodes, chi, psi;
  for (int n = 1; n <= 8; ++n) {
    std::vector<double> w(n), x(n), c(n), p(n);
    for (int a = 0; a < n; ++a) {
      w[a] = 1.0 / n;
      x[a] = 1.0 + 0.3 * a;
      c[a] = 1e-4 * (a + 1);
      p[a] = 1e-5;
    }
    weights.push_back(w);
    nodes.push_back(x);
    chi.push_back(c);
    psi.push_back(p);
  }
  const std::vector<double> coincident = {1.0, 1.0, 1.0};
  const std::vector<double> third = {1.0 / 3, 1.0 / 3, 1.0 / 3};
  DqmomSolver solver;
  DqmomSolver strict(1e-6, 0.5);
  DqmomDerivatives derivatives;
  const long before = allocations;
  for (int n = 1; n <= 8; ++n) {
    solver.compute(weights[n - 1], nodes[n - 1], chi[n - 1], psi[n - 1]);
    EXPECT_EQ(solver.info(), DqmomStatus::solved) << n;
    strict.compute(weights[n - 1], nodes[n - 1], chi[n - 1]);
    solver.derivatives(weights[n - 1], nodes[n - 1], chi[n - 1], derivatives);
  }
  solver.derivatives(third, coincident, third, derivatives);
  solver.compute(third, coincident, third);
  EXPECT_EQ(solver.info(), DqmomStatus::merged);
  solver.compute(third, coincident, std::vector<double>{});  // invalid sizes; vector{} is empty
  const long after = allocations;
  EXPECT_EQ(after - before, 0);
}

}  // namespace
