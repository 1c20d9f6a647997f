#pragma once
// Errors of the DEM reader and post-processing.
//
// Malformed input files throw InputFileError, whose message starts with "file:line: " (line 0
// when the problem concerns the whole file, e.g. a missing column) and says what was found
// and what is allowed. Invalid settings throw SettingsError naming the setting.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace polyseg::dem {

class InputFileError : public std::runtime_error {
 public:
  InputFileError(const std::filesystem::path& file, std::size_t line, const std::string& what);
  const std::filesystem::path& file() const { return file_; }
  /// 1-based line number; 0 when the error concerns the file as a whole.
  std::size_t line() const { return line_; }

 private:
  std::filesystem::path file_;
  std::size_t line_;
};

class SettingsError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace polyseg::dem
