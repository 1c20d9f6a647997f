// polyseg plot: draws the PNG figures of a run directory (cases/plot/plot_run.py, matplotlib).
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "commands.hpp"

namespace polyseg::cli {
namespace {

struct PlotOptions {
  std::string directory;
};

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void run_plot(const PlotOptions& options) {
  namespace fs = std::filesystem;
  if (!fs::exists(fs::path(options.directory) / "layers.csv")) {
    throw UsageError("'" + options.directory +
                     "' holds no layers.csv: give the --out directory of a polyseg run");
  }
  fs::path script = fs::path(POLYSEG_SOURCE_DIR) / "cases" / "plot" / "plot_run.py";
  // Debian's interpreter carries python3-matplotlib; a python3 earlier on PATH may not.
  const char* python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string command =
      std::string(python) + " " + quoted(script.string()) + " " + quoted(options.directory);
  int status = std::system(command.c_str());
  if (status != 0) throw std::runtime_error("plotting failed (" + command + ")");
}

}  // namespace

void register_plot(CLI::App& app, Action& action) {
  auto options = std::make_shared<PlotOptions>();
  CLI::App* command =
      app.add_subcommand("plot", "Draw the PNG figures of a run (like thesis Figs. 5.7-5.9, 5.12)");
  command->add_option("directory", options->directory, "Output directory of polyseg run")
      ->required();
  command->callback([options, &action] { action = [options] { run_plot(*options); }; });
}

}  // namespace polyseg::cli
