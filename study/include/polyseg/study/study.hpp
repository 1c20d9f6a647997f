#pragma once
// Work-precision study (issue 4, docs/study.md): a scene run over families of numerical
// settings (cells, scheme, integrator, tolerance, nodes), each run's wall time and its error
// against two references:
//  (1) the discretisation reference: the same model (same psd.mode and n) with the sweep's
//      `reference` settings (a much finer grid, second-order scheme, tight tolerances);
//  (2) the PSD reference: the 10-class transport of the same PSD (`psd_reference` settings:
//      psd.mode = "classes" on the fine grid), the exact solution n-node DQMOM approximates.
// Errors are measured on the layers of layers.csv (thesis §5.5) at every output time after
// t = 0: the layer mean diameter d = M1/M0 and the layer moments M0..M3, as the largest
// relative deviation over layers and times (`error_d`, `error_moments`).
//
// A sweep is a TOML file:
//   base          = ["section.key=value", ...]  overrides of every run (and the references)
//   reference     = [...]                       further overrides of the discretisation reference
//   psd_reference = [...]                       further overrides of the PSD reference
//   [[family]]    name = "...", set = [...], vary = "section.key", values = ["25", "50", ...]
// Each family runs base + set + [vary=value] for every value; a value "v;section.key=w;..."
// adds the assignments after its first ';' to that run (a 2D grid: cells_x and cells_z). A
// 2D flow scene (flow.type = "free_surface_2d" with a PSD) is run by run_flow2d_scene; its
// layers.csv is that of the far-field window. References are run once per
// (model, settings) and cached in OUT/references/ with their overrides, so a rerun with the
// same sweep reuses them (one discretisation reference per n that the families use; a family
// that varies psd.nodes is measured against the PSD reference only, which is its point). A run
// that fails keeps NaN errors (empty CSV fields) and its failure message.
#include <array>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace polyseg::study {

struct StudyFamily {
  std::string name;
  std::vector<std::string> overrides;
  std::string vary;
  std::vector<std::string> values;
};

struct StudySweep {
  std::vector<std::string> base;
  std::vector<std::string> reference;
  std::vector<std::string> psd_reference;
  std::vector<StudyFamily> families;
};

/// Reads a sweep file (format above); throws SceneError naming file, line and key.
StudySweep load_study_sweep(const std::filesystem::path& file);

/// Layer moments M0..M3 of a layers.csv by (time, layer).
using LayerMoments = std::map<std::pair<double, std::string>, std::array<double, 4>>;
/// Throws std::runtime_error naming the file when it cannot be read.
LayerMoments read_layer_moments(const std::filesystem::path& layers_csv);

struct LayerErrors {
  double mean_diameter = std::numeric_limits<double>::quiet_NaN();  ///< max |d - d_ref| / d_ref
  double moments = std::numeric_limits<double>::quiet_NaN();        ///< max_k |M_k - ref| / ref
  int compared = 0;  ///< (time, layer) pairs found in both (t = 0 excluded)
};
/// Compares the rows of `run` at the times and layers present in both (t > 0).
LayerErrors compare_layers(const LayerMoments& run, const LayerMoments& reference);

struct StudyRow {
  std::string family;
  std::string value;     ///< the varied setting's value
  std::string settings;  ///< all overrides of the run, ';'-separated
  int nodes = 0;
  int cells_z = 0;
  std::string scheme, integrator;
  double relative_tolerance = 0.0, fixed_step = 0.0;
  bool completed = false;
  std::string failure;
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;  ///< of the study's process over the run (single-threaded)
  long steps = 0;
  LayerErrors discretisation;  ///< against the same model on the reference settings
  LayerErrors psd;             ///< against the 10-class transport on the reference settings
};

/// Runs every family of `sweep` on `scene` in `output_directory` (runs/, references/), and
/// returns one row per run; `progress` (may be empty) is called after each run.
std::vector<StudyRow> run_study(const std::filesystem::path& scene, const StudySweep& sweep,
                                const std::filesystem::path& output_directory,
                                const std::function<void(const StudyRow&)>& progress = {});

void write_study_csv(const std::filesystem::path& file, const std::string& scene_name,
                     const std::vector<StudyRow>& rows);

}  // namespace polyseg::study
