#pragma once
// CSV files for time series and profiles, readable by numpy/pandas/matplotlib and by eye.
//
// Layout:
//   # key: value                  one line per comment (metadata, e.g. "# t: 0.5")
//   # units: t=s, layer=-, M1=m   the unit of every column, in column order
//   t,layer,M0,M1                 header row
//   0,bottom,1,0.0012535          data rows
// Numbers are written in the shortest form that reads back to the same double (std::to_chars),
// so a CSV round-trips bit for bit. Text fields (e.g. layer names) may not contain ',', '"',
// '#' or line breaks; names and units may not either. NaN and Inf are refused with an
// OutputError naming the column and row: the runner must never report a NaN as a result.
// A row is checked completely before anything is written. flush() ends a row group (one output
// time): the rows reach the operating system at once, so a crash later loses nothing written
// before.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace polyseg::io {

struct CsvColumn {
  std::string name;
  std::string unit;  ///< e.g. "m", "s", "1/s"; "-" for dimensionless
};

struct CsvComment {
  std::string key;
  std::string value;
};

/// One field of a mixed row: a number or a text label.
using CsvField = std::variant<double, std::string_view>;

class CsvWriter {
 public:
  /// Creates (or truncates) `file`, creating missing parent directories, and writes the
  /// comments, the units line and the header row (flushed). Throws OutputError on an invalid
  /// name, unit, comment or an unwritable file.
  CsvWriter(std::filesystem::path file, std::span<const CsvComment> comments,
            std::span<const CsvColumn> columns);

  /// Continues a file written by a CsvWriter with the same column names (checked), for a
  /// restart: keeps the comments, the header and the data rows whose first column is a number
  /// <= keep_through, drops the rest (rewritten atomically), then appends.
  static CsvWriter resume(std::filesystem::path file, std::span<const CsvColumn> columns,
                          double keep_through);

  /// Writes one row of numbers (one per column).
  void write_row(std::span<const double> values);
  /// Writes one row of numbers and text labels (one per column).
  void write_row(std::span<const CsvField> fields);
  /// Ends a row group: hands the buffered rows to the operating system.
  void flush();

  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  [[nodiscard]] std::size_t column_count() const { return columns_.size(); }
  /// Data rows in the file, including those kept by resume().
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  CsvWriter(std::filesystem::path file, std::span<const CsvColumn> columns, std::size_t rows);
  void append_number(std::string& line, double value, std::size_t column) const;
  void write_line(const std::string& line);

  std::filesystem::path file_;
  std::vector<CsvColumn> columns_;
  std::ofstream stream_;
  std::string line_;  // the row being written
  std::size_t rows_ = 0;
};

}  // namespace polyseg::io
