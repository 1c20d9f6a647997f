// polyseg compare: per-layer RMSE of a continuum run against DEM layer data (thesis §5.5.3).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "polyseg/dem/compare.hpp"

namespace polyseg::cli {
namespace {

struct CompareOptions {
  std::string dem;
  std::string run;
  std::string out;
  bool json = false;
};

/// A directory holding layers.csv, or the file itself.
std::filesystem::path layers_file(const std::string& option, const std::string& path) {
  std::filesystem::path file = path;
  if (std::filesystem::is_directory(file)) file /= "layers.csv";
  if (!std::filesystem::exists(file)) {
    throw UsageError(option + ": '" + file.string() + "' does not exist (give a layers.csv or its directory)");
  }
  return file;
}

void run_compare(const CompareOptions& options) {
  std::vector<dem::LayerRmse> rmse =
      dem::compare_layers(layers_file("--dem", options.dem), layers_file("--run", options.run));
  if (!options.out.empty()) dem::write_layer_rmse_csv(options.out, rmse);
  if (options.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& layer : rmse) {
      out.push_back({{"layer", layer.layer}, {"samples", layer.samples}, {"skipped", layer.skipped},
                     {"rmse_phi", layer.weights}, {"rmse_sigma", layer.weighted_nodes},
                     {"rmse_M1", layer.mean_diameter}, {"rmse_phi_per_node", layer.weights_per_node},
                     {"rmse_sigma_per_node", layer.weighted_nodes_per_node}});
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("RMSE over the DEM dump times (run interpolated linearly in time)\n\n");
  std::printf("  %-10s %8s %8s %14s %16s %14s\n", "layer", "samples", "skipped", "phi [-]", "sigma [m]", "M1 [m]");
  for (const auto& layer : rmse) {
    std::printf("  %-10s %8zu %8zu %14.4e %16.4e %14.4e\n", layer.layer.c_str(), layer.samples,
                layer.skipped, layer.weights, layer.weighted_nodes, layer.mean_diameter);
  }
}

}  // namespace

void register_compare(CLI::App& app, Action& action) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand("compare", "Per-layer RMSE of a continuum run against DEM layers.csv");
  command->add_option("--dem", options->dem, "DEM layers.csv or its directory (e.g. cases/dem/data/full-30deg/runner_layers)")->required();
  command->add_option("--run", options->run, "Output directory (or layers.csv) of polyseg run")->required();
  command->add_option("--out", options->out, "Also write the RMSE table as CSV");
  command->add_flag("--json", options->json, "Print JSON");
  command->callback([options, &action] { action = [options] { run_compare(*options); }; });
}

}  // namespace polyseg::cli
