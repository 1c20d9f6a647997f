// Right-hand-side evaluations per second of the transport operator on the periodic-chute
// column (nz = 150, h = 15 mm, Marks + D = 1.2e-5 m^2/s), for n = 2 and 4 nodes.
//   advection:          add_advection (upwind, limited)
//   diffusion+sources:  add_diffusion_and_sources on a stratified state (a DQMOM solve in
//                       every cell) and on a well-mixed state (the no-source fast path)
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true for medians.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "polyseg/transport/transport.hpp"

namespace {

using namespace polyseg::transport;

constexpr int kCells = 150;
constexpr double kDepth = 0.015;

struct Setup {
  std::unique_ptr<TransportOperator> op;
  std::vector<double> y, shear, pressure, rate;
  FlowFields flow() const { return {{}, {}, shear, pressure}; }
};

Setup make(int nodes, const std::string& scheme, bool stratified) {
  ClosureParameters segregation{{"c", 6e4}};
  ClosureParameters diffusivity{{"D", 1.2e-5}};
  PhysicalConstants constants;
  constants.inclination = 0.5236;
  Setup s;
  s.op = std::make_unique<TransportOperator>(
      Grid(1, kCells, 0.01, kDepth), nodes, StateLayout::packed(nodes),
      make_advection_scheme(scheme), make_segregation_velocity("marks", segregation),
      make_diffusivity("constant", diffusivity), constants, true);
  s.y.resize(2 * nodes * kCells);
  for (int j = 0; j < kCells; ++j) {
    const double z = (j + 0.5) / kCells;
    const double fine = stratified ? 0.5 * (1.0 + std::tanh((z - 0.5) / 0.1)) : 0.5;
    for (int a = 0; a < nodes; ++a) {
      const double spread = 0.6 + 0.8 * a / (nodes - 1);
      s.y[j * 2 * nodes + a] = 1.0 / nodes;
      s.y[j * 2 * nodes + nodes + a] = (fine * 1e-3 + (1 - fine) * 2e-3) * spread / nodes;
    }
    s.shear.push_back(385.0 * std::sqrt(1.0 - z));
    s.pressure.push_back(0.63 * 2000 * 9.81 * std::cos(0.5236) * kDepth * (1.0 - z));
  }
  s.rate.assign(s.y.size(), 0.0);
  return s;
}

void advection(benchmark::State& state, const std::string& scheme) {
  Setup s = make(static_cast<int>(state.range(0)), scheme, true);
  const FlowFields flow = s.flow();
  for (auto _ : state) {
    s.op->add_advection(s.y, flow, s.rate);
    benchmark::DoNotOptimize(s.rate.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void diffusion_and_sources(benchmark::State& state, bool stratified) {
  Setup s = make(static_cast<int>(state.range(0)), "upwind", stratified);
  const FlowFields flow = s.flow();
  for (auto _ : state) {
    s.op->add_diffusion_and_sources(s.y, flow, s.rate);
    benchmark::DoNotOptimize(s.rate.data());
  }
  const SourceStats stats = s.op->last_source_stats();
  state.counters["solves"] = static_cast<double>(stats.cells_solved + stats.cells_merged);
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(advection, upwind, std::string("upwind"))->Arg(2)->Arg(4);
BENCHMARK_CAPTURE(advection, limited, std::string("limited"))->Arg(2)->Arg(4);
BENCHMARK_CAPTURE(diffusion_and_sources, stratified, true)->Arg(2)->Arg(4);
BENCHMARK_CAPTURE(diffusion_and_sources, well_mixed, false)->Arg(2)->Arg(4);

}  // namespace

BENCHMARK_MAIN();
