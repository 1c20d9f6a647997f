#include "polyseg/dem/layers_csv.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <stdexcept>

#include "polyseg/dem/errors.hpp"
#include "text_fields.hpp"

namespace polyseg::dem {

namespace {

std::string format_number(double value) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::general, 17);
  return std::string(buffer, result.ptr);
}

std::vector<std::string> expected_header(int nodes) {
  std::vector<std::string> names{"t", "layer"};
  for (int k = 0; k < 2 * nodes; ++k) names.push_back(std::string("M").append(std::to_string(k)));
  for (const char* prefix : {"phi_", "xi_", "sigma_"})
    for (int a = 1; a <= nodes; ++a) names.push_back(std::string(prefix).append(std::to_string(a)));
  return names;
}

}  // namespace

std::string layers_csv_header(int nodes) {
  std::string header;
  for (const auto& name : expected_header(nodes)) {
    if (!header.empty()) header += ',';
    header += name;
  }
  return header;
}

std::string layers_csv_row(const std::string& layer, const LayerRecord& record) {
  std::string row = format_number(record.time) + "," + layer;
  for (const auto* values :
       {&record.moments, &record.weights, &record.nodes, &record.weighted_nodes})
    for (double value : *values) {
      row += ',';
      row += format_number(value);
    }
  return row;
}

LayerTable read_layers_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputFileError(file, 0, "cannot open the layers table for reading");
  LayerTable table;
  std::string line;
  std::size_t number = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++number;
    const auto text = detail::trim(line);
    if (text.empty() || text.front() == '#') continue;
    const auto fields = detail::split(text, ",", false);
    if (header.empty()) {
      for (auto field : fields) header.emplace_back(detail::trim(field));
      const std::size_t columns = header.size();
      if (columns < 5 || (columns - 2) % 5 != 0)
        throw InputFileError(
            file, number,
            "header has " + std::to_string(columns) +
                " columns; expected t,layer,M0..M{2n-1},phi_1..n,xi_1..n,sigma_1..n (2 + 5n)");
      table.nodes = static_cast<int>((columns - 2) / 5);
      const auto expected = expected_header(table.nodes);
      for (std::size_t i = 0; i < columns; ++i)
        if (header[i] != expected[i])
          throw InputFileError(file, number,
                               "column " + std::to_string(i + 1) + " is '" + header[i] +
                                   "', expected '" + expected[i] +
                                   "' (header: " + layers_csv_header(table.nodes) + ")");
      continue;
    }
    if (fields.size() != header.size())
      throw InputFileError(file, number,
                           "row has " + std::to_string(fields.size()) +
                               " fields, the header names " + std::to_string(header.size()));
    const auto n = static_cast<std::size_t>(table.nodes);
    std::vector<double> values(fields.size(), 0.0);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i == 1) continue;
      if (!detail::parse_double(fields[i], values[i]))
        throw InputFileError(file, number,
                             "column '" + header[i] + "' ('" +
                                 std::string(detail::trim(fields[i])) +
                                 "') is not a finite number");
    }
    const std::string layer(detail::trim(fields[1]));
    if (layer.empty()) throw InputFileError(file, number, "empty layer name");
    LayerRecord record;
    record.time = values[0];
    const auto column = values.begin() + 2;
    record.moments.assign(column, column + 2 * n);
    record.weights.assign(column + 2 * n, column + 3 * n);
    record.nodes.assign(column + 3 * n, column + 4 * n);
    record.weighted_nodes.assign(column + 4 * n, column + 5 * n);
    auto& records = table.layers[layer];
    if (!records.empty() && !(record.time > records.back().time))
      throw InputFileError(file, number,
                           "time " + format_number(record.time) + " of layer '" + layer +
                               "' is not after the previous one (" +
                               format_number(records.back().time) +
                               "); rows of a layer must be in increasing time");
    records.push_back(std::move(record));
  }
  if (header.empty()) throw InputFileError(file, number, "no header line");
  if (table.layers.empty()) throw InputFileError(file, number, "no data rows");
  return table;
}

}  // namespace polyseg::dem
