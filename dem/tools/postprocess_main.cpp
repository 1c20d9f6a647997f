// polyseg_dem_postprocess: command-line front end of polyseg::dem::postprocess for DEM runs
// (until `polyseg dem-postprocess` is wired into the main executable, which takes the same
// options). Every option maps to a PostprocessSettings field:
//   --input PATH (repeatable) --psd CSV --dt S --out DIR [--csv-interval S] [--first-time S]
//   [--base-types 1,3] [--base-height M] [--nodes N] [--inversion pd|wheeler]
//   [--layer-set thesis|runner] [--layers name[:anchor]:bottom:top,...] [--bin M]
//   [--profile-height M]
//   [--length-x M --length-y M] [--average-from S] [--average-to S] [--min-steady S]
//   [--theta DEG  (writes rheology.csv)]
// --layer-set thesis: three 4 mm layers stacked from the base (default); runner: the continuum
// runner's bottom / middle (centred at h/2) / top (below the surface) layers. --layers gives
// them explicitly, offsets in m from the anchor (base, middle or surface; default base).
#include <cstdlib>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "polyseg/dem/errors.hpp"
#include "polyseg/dem/postprocess.hpp"

namespace {

using polyseg::dem::SettingsError;

double to_number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) throw SettingsError(option + ": '" + text + "' is not a number");
  return value;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, separator);) parts.push_back(part);
  return parts;
}

polyseg::dem::PostprocessSettings parse(int argc, char** argv) {
  polyseg::dem::PostprocessSettings s;
  for (int i = 1; i < argc; ++i) {
    const std::string option = argv[i];
    if (i + 1 >= argc) throw SettingsError(option + ": missing value");
    const std::string value = argv[++i];
    if (option == "--input")
      s.inputs.emplace_back(value);
    else if (option == "--psd")
      s.psd_file = value;
    else if (option == "--dt")
      s.time_step = to_number(option, value);
    else if (option == "--out")
      s.output_directory = value;
    else if (option == "--csv-interval")
      s.csv_frame_interval = to_number(option, value);
    else if (option == "--first-time")
      s.first_time = to_number(option, value);
    else if (option == "--base-height")
      s.base_height = to_number(option, value);
    else if (option == "--nodes")
      s.nodes = static_cast<int>(to_number(option, value));
    else if (option == "--inversion")
      s.inversion = polyseg::pbe::parse_inversion_method(value);
    else if (option == "--bin")
      s.profile_bin_width = to_number(option, value);
    else if (option == "--profile-height")
      s.profile_height = to_number(option, value);
    else if (option == "--length-x")
      s.length_x = to_number(option, value);
    else if (option == "--length-y")
      s.length_y = to_number(option, value);
    else if (option == "--average-from")
      s.average_from = to_number(option, value);
    else if (option == "--average-to")
      s.average_to = to_number(option, value);
    else if (option == "--theta")
      s.inclination_deg = to_number(option, value);
    else if (option == "--min-steady")
      s.min_steady_duration = to_number(option, value);
    else if (option == "--base-types") {
      s.base_types.clear();
      for (const auto& type : split(value, ','))
        s.base_types.push_back(static_cast<int>(to_number(option, type)));
    } else if (option == "--layer-set") {
      if (value == "thesis")
        s.layers = polyseg::dem::default_layers();
      else if (value == "runner")
        s.layers = polyseg::dem::surface_anchored_layers();
      else
        throw SettingsError("--layer-set: '" + value + "' is unknown (valid: thesis, runner)");
    } else if (option == "--layers") {
      s.layers.clear();
      for (const auto& spec : split(value, ',')) {
        const auto parts = split(spec, ':');
        if (parts.size() != 3 && parts.size() != 4)
          throw SettingsError("--layers: '" + spec + "' is not name[:anchor]:bottom:top");
        const bool anchored = parts.size() == 4;
        s.layers.push_back({parts[0], to_number(option, parts[anchored ? 2 : 1]),
                            to_number(option, parts[anchored ? 3 : 2]),
                            anchored ? polyseg::dem::parse_layer_anchor(parts[1])
                                     : polyseg::dem::LayerAnchor::base});
      }
    } else {
      throw SettingsError(
          "unknown option '" + option +
          "' (valid: --input --psd --dt --out --csv-interval --first-time --base-types "
          "--base-height --nodes --inversion --layer-set --layers --bin --profile-height "
          "--length-x "
          "--length-y --average-from --average-to --min-steady --theta)");
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto summary = polyseg::dem::postprocess(parse(argc, argv));
    std::cout << "frames " << summary.frames << ", t = " << summary.first_time << " .. "
              << summary.last_time << " s, bed particles " << summary.bed_particles
              << ", base particles " << summary.base_particles << ", mean bed depth "
              << summary.mean_bed_depth << " m\n";
    std::cout << "flow steady from: "
              << (summary.flow_steady_from ? std::to_string(*summary.flow_steady_from) + " s"
                                           : "not steady")
              << '\n';
    for (const auto& [layer, t] : summary.segregation_steady_from)
      std::cout << "segregation (" << layer
                << ") steady from: " << (t ? std::to_string(*t) + " s" : "not steady") << '\n';
    for (const auto& file : summary.written) std::cout << "wrote " << file.string() << '\n';
  } catch (const std::exception& error) {
    std::cerr << "polyseg_dem_postprocess: " << error.what() << '\n';
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
