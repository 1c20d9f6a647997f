#include "polyseg/io/csv_writer.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <set>
#include <sstream>
#include <system_error>

#include "polyseg/io/output_error.hpp"
#include "text_format.hpp"

namespace polyseg::io {
namespace {

std::string describe(const std::filesystem::path& file) {
  return "CSV '" + file.string() + "'";
}

void check_columns(const std::filesystem::path& file, std::span<const CsvColumn> columns) {
  if (columns.empty()) throw OutputError(describe(file) + ": no columns given");
  std::set<std::string> seen;
  for (const CsvColumn& column : columns) {
    if (!detail::is_plain_field(column.name, false))
      throw OutputError(describe(file) + ": column name '" + column.name +
                        "' must be non-empty without ',', '\"', '#' or line breaks");
    if (!detail::is_plain_field(column.unit, false) || column.unit.find('=') != std::string::npos)
      throw OutputError(describe(file) + ": unit '" + column.unit + "' of column '" + column.name +
                        "' must be non-empty (\"-\" if dimensionless) without "
                        "',', '=', '\"', '#' or line breaks");
    if (!seen.insert(column.name).second)
      throw OutputError(describe(file) + ": column name '" + column.name + "' repeats");
  }
}

std::string header_row(std::span<const CsvColumn> columns) {
  std::string row;
  for (std::size_t c = 0; c < columns.size(); ++c) row += (c ? "," : "") + columns[c].name;
  return row;
}

std::string units_line(std::span<const CsvColumn> columns) {
  std::string line = "# units: ";
  for (std::size_t c = 0; c < columns.size(); ++c)
    line += (c ? ", " : "") + columns[c].name + "=" + columns[c].unit;
  return line;
}

}  // namespace

CsvWriter::CsvWriter(std::filesystem::path file, std::span<const CsvComment> comments,
                     std::span<const CsvColumn> columns)
    : file_(std::move(file)), columns_(columns.begin(), columns.end()) {
  check_columns(file_, columns);
  std::string preamble;
  for (const CsvComment& comment : comments) {
    if (!detail::is_plain_field(comment.key, false) || comment.key.find(':') != std::string::npos)
      throw OutputError(describe(file_) + ": comment key '" + comment.key +
                        "' must be non-empty without ':', ',', '\"', '#' or line breaks");
    if (comment.value.find_first_of("\r\n") != std::string::npos)
      throw OutputError(describe(file_) + ": comment '" + comment.key +
                        "' has a line break in its value");
    preamble += "# " + comment.key + ": " + comment.value + "\n";
  }
  preamble += units_line(columns_) + "\n" + header_row(columns_) + "\n";
  std::error_code error;
  if (file_.has_parent_path()) std::filesystem::create_directories(file_.parent_path(), error);
  stream_.open(file_, std::ios::binary | std::ios::trunc);
  if (!stream_) throw OutputError("cannot create " + describe(file_));
  write_line(preamble);
  flush();
}

CsvWriter::CsvWriter(std::filesystem::path file, std::span<const CsvColumn> columns,
                     std::size_t rows)
    : file_(std::move(file)), columns_(columns.begin(), columns.end()), rows_(rows) {
  stream_.open(file_, std::ios::binary | std::ios::app);
  if (!stream_) throw OutputError("cannot append to " + describe(file_));
}

CsvWriter CsvWriter::resume(std::filesystem::path file, std::span<const CsvColumn> columns,
                            double keep_through) {
  check_columns(file, columns);
  std::ifstream input(file, std::ios::binary);
  if (!input) throw OutputError("cannot resume " + describe(file) + ": it cannot be read");
  const std::string expected_header = header_row(columns);
  std::string kept, line;
  bool header_seen = false;
  std::size_t rows = 0, line_number = 0;
  while (std::getline(input, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!header_seen) {
      if (line.empty() || line.front() == '#') {
        kept += line + "\n";
        continue;
      }
      if (line != expected_header)
        throw OutputError("cannot resume " + describe(file) + ": header '" + line + "' (line " +
                          std::to_string(line_number) + ") differs from '" + expected_header + "'");
      header_seen = true;
      kept += line + "\n";
      continue;
    }
    double first = 0.0;
    if (!detail::parse_double(std::string_view(line).substr(0, line.find(',')), first))
      break;  // a torn last line or text: everything from here on is dropped
    if (first > keep_through) break;
    kept += line + "\n";
    ++rows;
  }
  if (!header_seen) throw OutputError("cannot resume " + describe(file) + ": no header row found");
  input.close();
  detail::replace_file(file, kept);
  return CsvWriter(std::move(file), columns, rows);
}

void CsvWriter::append_number(std::string& line, double value, std::size_t column) const {
  if (!std::isfinite(value)) {
    std::ostringstream message;
    message << describe(file_) << ": refusing to write " << value << " in column '"
            << columns_[column].name << "' of data row " << rows_ + 1
            << ": every value must be finite";
    throw OutputError(message.str());
  }
  detail::append_shortest(line, value);
}

void CsvWriter::write_row(std::span<const double> values) {
  if (values.size() != columns_.size())
    throw OutputError(describe(file_) + ": row has " + std::to_string(values.size()) +
                      " values, the header has " + std::to_string(columns_.size()) + " columns");
  // One buffer for every row: a row allocated its own string before.
  line_.clear();
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (c) line_ += ',';
    append_number(line_, values[c], c);
  }
  line_ += '\n';
  write_line(line_);
  ++rows_;
}

void CsvWriter::write_row(std::span<const CsvField> fields) {
  if (fields.size() != columns_.size())
    throw OutputError(describe(file_) + ": row has " + std::to_string(fields.size()) +
                      " fields, the header has " + std::to_string(columns_.size()) + " columns");
  std::string line;
  for (std::size_t c = 0; c < fields.size(); ++c) {
    if (c) line += ',';
    if (const double* value = std::get_if<double>(&fields[c])) {
      append_number(line, *value, c);
      continue;
    }
    const std::string_view text = std::get<std::string_view>(fields[c]);
    if (!detail::is_plain_field(text, false))
      throw OutputError(describe(file_) + ": text '" + std::string(text) + "' in column '" +
                        columns_[c].name + "' of data row " + std::to_string(rows_ + 1) +
                        " must be non-empty without ',', '\"', '#' or line breaks");
    line += text;
  }
  line += '\n';
  write_line(line);
  ++rows_;
}

void CsvWriter::write_line(const std::string& line) {
  stream_.write(line.data(), static_cast<std::streamsize>(line.size()));
  if (!stream_)
    throw OutputError("cannot write to " + describe(file_) + ": " + std::strerror(errno));
}

void CsvWriter::flush() {
  stream_.flush();
  if (!stream_) throw OutputError("cannot flush " + describe(file_) + ": " + std::strerror(errno));
}

}  // namespace polyseg::io
