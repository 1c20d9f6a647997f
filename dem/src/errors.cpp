#include "polyseg/dem/errors.hpp"

namespace polyseg::dem {

namespace {
std::string located(const std::filesystem::path& file, std::size_t line, const std::string& what) {
  return file.string() + ":" + std::to_string(line) + ": " + what;
}
}  // namespace

InputFileError::InputFileError(const std::filesystem::path& file, std::size_t line,
                               const std::string& what)
    : std::runtime_error(located(file, line, what)), file_(file), line_(line) {}

}  // namespace polyseg::dem
