// Moment inversions per second for each method and n = 1..10 (one core).
// Input: the exact moments of Gamma(4, 0.25) (mean 1, well conditioned up to n = 10), so every
// n runs the full n-node path.
#include <benchmark/benchmark.h>

#include <vector>

#include "moment_space.hpp"
#include "polyseg/pbe/inversion.hpp"
#include "polyseg/pbe/moments.hpp"

namespace {

using polyseg::pbe::InversionMethod;

void invert(benchmark::State& state, InversionMethod method) {
  const int n = static_cast<int>(state.range(0));
  polyseg::pbe::Distribution gamma{polyseg::pbe::Distribution::Kind::gamma, 4.0, 0.25};
  const std::vector<double> moments = polyseg::pbe::distribution_moments(gamma, 2 * n);
  polyseg::pbe::QuadratureInverter inverter(method);
  for (auto _ : state) {
    benchmark::DoNotOptimize(moments.data());
    inverter.compute(moments, n);
    benchmark::DoNotOptimize(inverter.nodes().data());
    benchmark::ClobberMemory();
  }
  if (inverter.info() != polyseg::pbe::InversionStatus::success)
    state.SkipWithError("inversion did not succeed");
  state.SetItemsProcessed(state.iterations());
}

void BM_InvertProductDifference(benchmark::State& state) {
  invert(state, InversionMethod::product_difference);
}
void BM_InvertWheeler(benchmark::State& state) {
  invert(state, InversionMethod::wheeler);
}

BENCHMARK(BM_InvertProductDifference)->DenseRange(1, 10);
BENCHMARK(BM_InvertWheeler)->DenseRange(1, 10);

/// The Golub-Welsch step alone on the Jacobi matrix of Gamma(4, 1) in the inverter's scaled
/// coordinate (Laguerre recurrence a_k = 2k + 4, b_k = k (k + 3), centred on the mean 4 and
/// divided by the standard deviation 2): the hot path (closed form for n = 2, bracketed root
/// finding for n = 3, 4, first-row QL beyond), first-row QL alone, and Eigen's
/// SelfAdjointEigenSolver::computeFromTridiagonal.
void golub_welsch(benchmark::State& state, polyseg::pbe::detail::JacobiEigenPath path) {
  const int n = static_cast<int>(state.range(0));
  double a[polyseg::pbe::kMaxNodes + 1], b[polyseg::pbe::kMaxNodes + 1];
  for (int k = 0; k < n; ++k) {
    a[k] = (2 * k + 4 - 4) / 2.0;
    b[k] = k * (k + 3.0) / 4.0;
  }
  double nodes[polyseg::pbe::kMaxNodes], weights[polyseg::pbe::kMaxNodes];
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    polyseg::pbe::detail::gauss_from_jacobi(a, b, n, nodes, weights, path);
    benchmark::DoNotOptimize(nodes);
    benchmark::DoNotOptimize(weights);
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_GolubWelschFast(benchmark::State& state) {
  golub_welsch(state, polyseg::pbe::detail::JacobiEigenPath::fast);
}
void BM_GolubWelschQl(benchmark::State& state) {
  golub_welsch(state, polyseg::pbe::detail::JacobiEigenPath::ql);
}
void BM_GolubWelschEigen(benchmark::State& state) {
  golub_welsch(state, polyseg::pbe::detail::JacobiEigenPath::eigen);
}
BENCHMARK(BM_GolubWelschFast)->Arg(2)->Arg(3)->Arg(4)->Arg(8);
BENCHMARK(BM_GolubWelschQl)->Arg(3)->Arg(4)->Arg(8);
BENCHMARK(BM_GolubWelschEigen)->Arg(2)->Arg(4)->Arg(8);

}  // namespace
