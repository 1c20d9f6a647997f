// Time of the default chute scene (cases/periodic_chute.toml: transient mu(I) flow from rest,
// n-node DQMOM, 8 s of flow) against cells over the depth and nodes, without output writing:
// the time a user waits for the physics, with the exact Jacobian (jac:1, the default) and with
// the previous difference quotients (jac:0), with the scene's BDF (bdf:1) and with the
// ESDIRK4(3)6L 'implicit' (bdf:0), in the same run. Counters: steps, right-hand sides, Newton
// iterations, Jacobians, Newton-matrix setups, and the CPU time per step and cell [ns].
//   build/bench/model/polyseg_chute_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <ctime>
#include <string>

#include "polyseg/integrators/integrator.hpp"
#include "polyseg/model/chute_model.hpp"

namespace {

void default_scene(benchmark::State& state) {
  int cells = static_cast<int>(state.range(0));
  int nodes = static_cast<int>(state.range(1));
  const bool exact = state.range(2) != 0;
  const bool bdf = state.range(3) != 0;
  polyseg::model::Scene scene = polyseg::model::load_scene(
      std::string(POLYSEG_CASES_DIR) + "/periodic_chute.toml",
      {"geometry.cells_z=" + std::to_string(cells), "psd.nodes=" + std::to_string(nodes),
       std::string("numerics.jacobian=") + (exact ? "\"exact\"" : "\"difference_quotient\""),
       std::string("numerics.integrator=") + (bdf ? "\"bdf\"" : "\"implicit\"")});
  polyseg::integrators::IntegratorStats stats;
  double cpu_seconds = 0.0;
  for (auto _ : state) {
    const std::clock_t start = std::clock();
    polyseg::model::ChuteModel model(scene);
    auto integrator =
        polyseg::integrators::make_integrator(model.integrator_settings(), model.ode_system());
    std::vector<double> y = model.initial_state();
    integrator->reset(0.0, y);
    integrator->advance(scene.output.end_time, y);
    stats = integrator->stats();
    benchmark::DoNotOptimize(y.data());
    cpu_seconds += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs_explicit"] = static_cast<double>(stats.explicit_rhs_evals);
  state.counters["rhs_implicit"] = static_cast<double>(stats.implicit_rhs_evals);
  state.counters["newton"] = static_cast<double>(stats.nonlinear_iterations);
  state.counters["jacobians"] = static_cast<double>(stats.jacobian_evals);
  state.counters["setups"] = static_cast<double>(stats.linear_setups);
  state.counters["ns_per_step_cell"] =
      1e9 * cpu_seconds / static_cast<double>(state.iterations() * stats.steps * cells);
}

BENCHMARK(default_scene)
    ->ArgsProduct({{75, 150, 300}, {1, 2, 3, 4}, {1, 0}, {1, 0}})
    ->ArgNames({"nz", "n", "jac", "bdf"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

// The cost per step against the number of cells, one refinement further (n = 2 only: n = 4
// on 600 cells takes ~10 s).
BENCHMARK(default_scene)
    ->ArgsProduct({{600}, {2, 4}, {1, 0}, {1, 0}})
    ->ArgNames({"nz", "n", "jac", "bdf"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
