#pragma once
// The layers.csv table shared by the DEM post-processing and the continuum runner.
//
// Header: t,layer,M0,...,M{2n-1},phi_1..phi_n,xi_1..xi_n,sigma_1..sigma_n; one row per time
// and layer; t in s (from the start of the flow), layer a name (bottom, middle, top), the
// moments of the volume-based PSD in SI units (M_k in m^k, M_0 = 1), weights phi_a (-),
// nodes xi_a (m) and weighted nodes sigma_a = phi_a xi_a (m). Lines starting with '#' are
// comments. Reading checks the header and every number, naming file and line on error.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace polyseg::dem {

struct LayerRecord {
  double time = 0.0;
  std::vector<double> moments;  ///< M_0..M_{2n-1}
  std::vector<double> weights, nodes, weighted_nodes;
};

/// Records per layer name, each in increasing time.
struct LayerTable {
  int nodes = 0;
  std::map<std::string, std::vector<LayerRecord>> layers;
};

LayerTable read_layers_csv(const std::filesystem::path& file);

/// Header line (without newline) for n nodes.
std::string layers_csv_header(int nodes);

/// One row (without newline) with 17 significant digits.
std::string layers_csv_row(const std::string& layer, const LayerRecord& record);

}  // namespace polyseg::dem
