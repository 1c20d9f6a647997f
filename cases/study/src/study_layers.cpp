// Layer moments of a run's layers.csv and their deviation from a reference run.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "polyseg/cases/study.hpp"

namespace polyseg::cases {

LayerMoments read_layer_moments(const std::filesystem::path& layers_csv) {
  std::ifstream in(layers_csv);
  if (!in) throw std::runtime_error(layers_csv.string() + ": cannot open");
  std::string line;
  std::vector<std::string> header;
  LayerMoments out;
  auto split = [](const std::string& text) {
    std::vector<std::string> fields;
    std::stringstream stream(text);
    for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
    return fields;
  };
  int column_t = -1, column_layer = -1, column_m0 = -1;
  for (int row = 0; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields = split(line);
    if (header.empty()) {
      header = fields;
      for (int i = 0; i < static_cast<int>(header.size()); ++i) {
        if (header[i] == "t") column_t = i;
        if (header[i] == "layer") column_layer = i;
        if (header[i] == "M0") column_m0 = i;
      }
      if (column_t < 0 || column_layer < 0 || column_m0 < 0 ||
          column_m0 + 3 >= static_cast<int>(header.size()) || header[column_m0 + 3] != "M3") {
        throw std::runtime_error(layers_csv.string() +
                                 ": the header lacks the columns t, layer, M0..M3");
      }
      continue;
    }
    ++row;
    if (fields.size() != header.size()) {
      throw std::runtime_error(layers_csv.string() + ": data row " + std::to_string(row) + " has " +
                               std::to_string(fields.size()) + " fields, the header " +
                               std::to_string(header.size()));
    }
    std::array<double, 4> moments{};
    for (int k = 0; k < 4; ++k) moments[k] = std::stod(fields[column_m0 + k]);
    out[{std::stod(fields[column_t]), fields[column_layer]}] = moments;
  }
  return out;
}

LayerErrors compare_layers(const LayerMoments& run, const LayerMoments& reference) {
  LayerErrors errors;
  double worst_d = 0.0, worst_m = 0.0;
  for (const auto& [key, moments] : run) {
    if (key.first <= 0.0) continue;
    auto match = reference.find(key);
    if (match == reference.end()) continue;
    const std::array<double, 4>& ref = match->second;
    ++errors.compared;
    double d = moments[1] / moments[0], d_ref = ref[1] / ref[0];
    worst_d = std::max(worst_d, std::abs(d - d_ref) / d_ref);
    for (int k = 0; k < 4; ++k) worst_m = std::max(worst_m, std::abs(moments[k] - ref[k]) / ref[k]);
  }
  if (errors.compared > 0) {
    errors.mean_diameter = worst_d;
    errors.moments = worst_m;
  }
  return errors;
}

}  // namespace polyseg::cases
