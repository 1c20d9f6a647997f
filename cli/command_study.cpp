// polyseg study: a work-precision sweep of a scene (docs/study.md): wall time and error
// against a discretisation and a PSD reference for families of numerical settings.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "installed_files.hpp"
#include "polyseg/model/scene.hpp"
#include "polyseg/study/study.hpp"

namespace polyseg::cli {
namespace {

struct StudyCommandOptions {
  std::string scene;
  std::string sweep = shared_file("study/sweep.toml").string();
  std::string out;
};

void run_study_command(const StudyCommandOptions& options) {
  namespace fs = std::filesystem;
  if (!fs::exists(options.sweep))
    throw UsageError("--sweep '" + options.sweep + "' does not exist");
  study::StudySweep sweep = study::load_study_sweep(options.sweep);
  std::string name = model::load_scene(options.scene, sweep.base).name;
  fs::path out = options.out.empty() ? fs::path("results/study") / name : fs::path(options.out);
  fs::create_directories(out);
  std::printf("%-34s %-8s %9s %9s %8s %11s %11s\n", "family", "value", "wall [s]", "CPU [s]",
              "steps", "err d disc", "err d psd");
  auto show = [](const study::StudyRow& row) {
    if (!row.completed) {
      std::printf("%-34s %-8s failed: %s\n", row.family.c_str(), row.value.c_str(),
                  row.failure.substr(0, 160).c_str());
    } else {
      std::printf("%-34s %-8s %9.3f %9.3f %8ld %11.3e %11.3e\n", row.family.c_str(),
                  row.value.c_str(), row.wall_seconds, row.cpu_seconds, row.steps,
                  row.discretisation.mean_diameter, row.psd.mean_diameter);
    }
    std::fflush(stdout);
  };
  std::vector<study::StudyRow> rows = study::run_study(options.scene, sweep, out, show);
  study::write_study_csv(out / "study.csv", name, rows);
  std::printf("table              %s\n", (out / "study.csv").string().c_str());
}

}  // namespace

void register_study(CLI::App& app, Action& action) {
  auto options = std::make_shared<StudyCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "study", "Work-precision sweep of a scene: wall time and error per numerical setting");
  command->add_option("scene", options->scene, "Scene file, e.g. cases/periodic_chute.toml")
      ->required();
  command->add_option(
      "--sweep", options->sweep,
      "Sweep file: base, references, families (default: the installed bench/study/sweep.toml)");
  command->add_option("--out,-o", options->out,
                      "Output directory: runs/, references/, study.csv (default "
                      "results/study/SCENE_NAME)");
  command->callback([options, &action] { action = [options] { run_study_command(*options); }; });
}

}  // namespace polyseg::cli
