// DQMOM source solves per second for n = 1..8 (one core). Input: the Gauss quadrature of
// Gamma(4, 0.25) as nodes and weights, chi_a = 1e-3 (a + 1) phi_a, psi_a = 1e-4 phi_a.
#include <benchmark/benchmark.h>

#include <vector>

#include "polyseg/pbe/dqmom.hpp"
#include "polyseg/pbe/inversion.hpp"
#include "polyseg/pbe/moments.hpp"

namespace {

void BM_DqmomSolve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  polyseg::pbe::Distribution gamma{polyseg::pbe::Distribution::Kind::gamma, 4.0, 0.25};
  const auto moments = polyseg::pbe::distribution_moments(gamma, 2 * n);
  polyseg::pbe::QuadratureInverter inverter;
  inverter.compute(moments, n);
  std::vector<double> weights(n), nodes(n), chi(n), psi(n);
  for (int a = 0; a < n; ++a) {
    weights[a] = inverter.weights()[a];
    nodes[a] = inverter.nodes()[a];
    chi[a] = 1e-3 * (a + 1) * weights[a];
    psi[a] = 1e-4 * weights[a];
  }
  polyseg::pbe::DqmomSolver solver;
  for (auto _ : state) {
    benchmark::DoNotOptimize(weights.data());
    solver.compute(weights, nodes, chi, psi);
    benchmark::DoNotOptimize(solver.c_xi().data());
    benchmark::ClobberMemory();
  }
  if (solver.info() != polyseg::pbe::DqmomStatus::solved)
    state.SkipWithError("DQMOM solve did not succeed");
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_DqmomSolve)->DenseRange(1, 8);

}  // namespace
