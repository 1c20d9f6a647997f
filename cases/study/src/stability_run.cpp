// Running one case of the stiff/extreme suite and checking it (contract in stability.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "polyseg/cases/chute_model.hpp"
#include "polyseg/cases/runner.hpp"
#include "polyseg/cases/scene_reader.hpp"
#include "polyseg/cases/stability.hpp"

namespace polyseg::cases {
namespace {

/// Collects what the engine writes to std::cerr (warnings) while a case runs.
class StderrCapture {
 public:
  StderrCapture() : previous_(std::cerr.rdbuf(buffer_.rdbuf())) {}
  ~StderrCapture() { std::cerr.rdbuf(previous_); }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;
  std::string text() const { return buffer_.str(); }

 private:
  std::ostringstream buffer_;
  std::streambuf* previous_;
};

std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  const std::string prefix = "polyseg: ";
  if (line.rfind(prefix, 0) == 0) line = line.substr(prefix.size());
  return line;
}

/// False when any numeric field of layers.csv (all columns but the layer name) is NaN/Inf.
bool layers_file_finite(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::stringstream fields(line);
    std::string field;
    for (int column = 0; std::getline(fields, field, ','); ++column) {
      if (column == 1) continue;
      char* end = nullptr;
      double value = std::strtod(field.c_str(), &end);
      if (end == field.c_str() || !std::isfinite(value)) return false;
    }
  }
  return true;
}

void record_extremes(const ChuteModel& model, std::span<const double> y, StabilityResult& result) {
  int n = model.nodes();
  std::size_t stride = y.size() / model.cells();
  for (int c = 0; c < model.cells(); ++c) {
    for (int a = 0; a < n; ++a) {
      double phi = y[c * stride + a];
      result.min_weight = std::min(result.min_weight, phi);
      if (phi > 0.0) {
        double xi = y[c * stride + n + a] / phi;
        result.min_node = std::min(result.min_node, xi);
        result.max_node = std::max(result.max_node, xi);
      }
    }
  }
}

/// Start "classes": the quadrature is the class table itself (n = K), or n coincident copies
/// of a one-class PSD, integrated on the ChuteModel as run_scene does (clip at output times).
void run_class_start(const StabilityCase& c, Scene scene, StabilityResult& result) {
  const ClassTable& table = scene.initial.lower;
  const int classes = static_cast<int>(table.diameters.size());
  const int n = c.start_nodes > 0 ? c.start_nodes : classes;
  if (scene.initial.stratified || (classes != 1 && n != classes)) {
    throw SceneError(c.scene_file.string() + ": case '" + c.name +
                     "': start = 'classes' needs a well-mixed PSD and nodes = its number of "
                     "classes (" +
                     std::to_string(classes) + "), or a one-class PSD");
  }
  scene.psd.nodes = n;
  ChuteModel model(scene);
  std::vector<double> y(model.state_size(), 0.0);
  const std::size_t stride = model.state_size() / model.cells();
  for (int cell = 0; cell < model.cells(); ++cell) {
    for (int a = 0; a < n; ++a) {
      double phi = classes == 1 ? 1.0 / n : table.fractions[a];
      double xi = classes == 1 ? table.diameters[0] : table.diameters[a];
      y[cell * stride + a] = phi;
      y[cell * stride + n + a] = phi * xi;
    }
  }
  const double m0_start = model.total_moment(y, 0);
  record_extremes(model, y, result);

  integrators::IntegratorSettings settings;
  settings.method = scene.numerics.integrator;
  settings.relative_tolerance = scene.numerics.relative_tolerance;
  settings.absolute_tolerance = scene.numerics.absolute_tolerance;
  settings.fixed_step = scene.numerics.fixed_step;
  settings.max_step = scene.numerics.max_step;
  std::unique_ptr<integrators::Integrator> integrator;
  try {
    integrator = integrators::make_integrator(settings, model.ode_system());
  } catch (const std::invalid_argument& error) {
    throw SceneError(scene.file.string() + ": key 'numerics': " + error.what());
  }
  integrator->reset(0.0, y);
  const double interval = scene.output.interval;
  const long outputs = std::lround(scene.output.end_time / interval);
  auto wall_start = std::chrono::steady_clock::now();
  try {
    for (long k = 1; k <= outputs; ++k) {
      integrator->advance(std::min(scene.output.end_time, k * interval), y);
      if (!std::all_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); })) {
        result.finite = false;
        break;
      }
      transport::ClipReport clipped = model.clip(y);
      if (clipped.weights_clipped + clipped.nodes_clipped > 0) {
        result.clipped_values += clipped.weights_clipped + clipped.nodes_clipped;
        integrator->reset(integrator->time(), y);
      }
      record_extremes(model, y, result);
      transport::SourceStats sources = model.source_stats(y);
      result.merged_source_cells += sources.cells_merged;
      result.singular_source_cells += sources.cells_singular;
    }
    result.completed = result.finite;
  } catch (const integrators::IntegrationError& error) {
    result.message = error.what();
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.steps = integrator->stats().steps;
  result.m0_drift = std::abs(model.total_moment(y, 0) - m0_start) / m0_start;
}

void run_with_runner(const StabilityCase& c, const StabilityOptions& options,
                     const std::vector<std::string>& overrides, StabilityResult& result) {
  RunOptions run;
  run.scene_file = c.scene_file;
  run.overrides = overrides;
  run.output_directory = options.output_directory / c.name;
  run.progress = false;
  run.write_profiles = false;
  try {
    RunSummary summary = run_scene(run);
    result.completed = true;
    result.steps = summary.steps;
    result.wall_seconds = summary.wall_seconds;
    result.min_weight = summary.min_weight;
    result.min_node = summary.min_node;
    result.max_node = summary.max_node;
    result.m0_drift = summary.m0_relative_drift;
    result.clipped_values = summary.clipped_values;
    result.merged_source_cells = summary.merged_source_cells;
    result.singular_source_cells = summary.singular_source_cells;
    result.layer_inversions_reduced = summary.layer_inversions_reduced;
    result.finite = layers_file_finite(run.output_directory / "layers.csv") &&
                    std::isfinite(summary.m0_relative_drift) && std::isfinite(summary.min_weight);
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& error) {
    result.message = error.what();
  }
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

void check(const StabilityCase& c, const StabilityOptions& options, const std::string& warnings,
           StabilityResult& result) {
  auto& failures = result.failures;
  if (c.expect == StabilityExpectation::refused) {
    if (!result.refused) {
      failures.push_back("expected a refusal containing '" + c.expected_message +
                         "' but the case ran");
    } else if (result.message.find(c.expected_message) == std::string::npos) {
      failures.push_back("refused, but the message lacks '" + c.expected_message + "'");
    }
    return;
  }
  if (!result.completed) {
    failures.push_back((result.refused ? "refused: " : "did not reach end_time: ") +
                       result.message);
    return;
  }
  if (!result.finite) failures.push_back("NaN or Inf in the state or layers.csv");
  if (result.min_weight < 0.0)
    failures.push_back("negative weight " + format("%.3e", result.min_weight));
  if (result.clipped_values > c.max_clipped) {
    failures.push_back(std::to_string(result.clipped_values) + " clipped values (allowed " +
                       std::to_string(c.max_clipped) + ")");
  }
  const double slack = 1e-12;
  if (result.min_node < result.size_min * (1.0 - slack) ||
      result.max_node > result.size_max * (1.0 + slack)) {
    failures.push_back("nodes [" + format("%.17g", result.min_node) + ", " +
                       format("%.17g", result.max_node) + "] m leave the initial size range");
  }
  if (!(result.m0_drift <= options.m0_tolerance)) {
    failures.push_back("M0 drift " + format("%.3e", result.m0_drift) + " > " +
                       format("%.0e", options.m0_tolerance));
  }
  if (!c.expected_message.empty() && warnings.find(c.expected_message) == std::string::npos) {
    failures.push_back("the expected warning '" + c.expected_message + "' was not printed");
  }
}

std::string observed_notes(const StabilityCase& c, const StabilityResult& r,
                           const std::string& warnings) {
  std::string notes = c.note;
  auto add = [&notes](const std::string& text) { notes += (notes.empty() ? "" : "; ") + text; };
  if (c.start == StabilityStart::classes) add("class start (direct ChuteModel)");
  if (r.refused) add("refused: " + r.message);
  if (!warnings.empty()) add("warns: " + first_line(warnings));
  if (r.clipped_values > 0) add(std::to_string(r.clipped_values) + " clipped values");
  if (r.merged_source_cells > 0) {
    add(std::to_string(r.merged_source_cells) + " merged-node source cells");
  }
  if (r.singular_source_cells > 0) {
    add(std::to_string(r.singular_source_cells) + " singular source cells (zero sources)");
  }
  if (r.layer_inversions_reduced > 0) {
    add(std::to_string(r.layer_inversions_reduced) + " reduced layer inversions");
  }
  for (const std::string& failure : r.failures) add("FAILED: " + failure);
  return notes;
}

}  // namespace

StabilityResult run_stability_case(const StabilityCase& c, const StabilityOptions& options) {
  StabilityResult result;
  result.name = c.name;
  result.min_weight = result.min_node = std::numeric_limits<double>::infinity();
  result.max_node = -std::numeric_limits<double>::infinity();
  std::vector<std::string> overrides = c.overrides;
  if (options.reduced) {
    overrides.insert(overrides.end(), c.reduced_overrides.begin(), c.reduced_overrides.end());
  }
  std::string warnings;
  {
    StderrCapture capture;
    try {
      Scene scene = load_scene(c.scene_file, overrides);
      result.size_min = scene.initial.lower.diameters.front();
      result.size_max = scene.initial.lower.diameters.back();
      result.nodes =
          c.start == StabilityStart::classes && c.start_nodes > 0 ? c.start_nodes : scene.psd.nodes;
      result.cells_z = scene.geometry.cells_z;
      if (c.start == StabilityStart::classes) {
        run_class_start(c, std::move(scene), result);
      } else {
        run_with_runner(c, options, overrides, result);
      }
    } catch (const SceneError& error) {
      // A refusal: the scene, or the physics it asks for, has no valid run.
      result.message = error.what();
      result.refused = true;
    }
    warnings = capture.text();
  }
  check(c, options, warnings, result);
  result.notes = observed_notes(c, result, warnings);
  return result;
}

}  // namespace polyseg::cases
