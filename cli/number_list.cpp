#include <charconv>
#include <cmath>

#include "commands.hpp"

namespace polyseg::cli {

std::vector<double> parse_number_list(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = text.find(',', start);
    std::string entry =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    auto first = entry.find_first_not_of(' ');
    auto last = entry.find_last_not_of(' ');
    entry = first == std::string::npos ? std::string{} : entry.substr(first, last - first + 1);
    double value = 0.0;
    auto [end, error] = std::from_chars(entry.data(), entry.data() + entry.size(), value);
    if (entry.empty() || error != std::errc{} || end != entry.data() + entry.size()) {
      throw UsageError(option + ": entry " + std::to_string(values.size() + 1) + " '" + entry +
                       "' is not a number (expected a comma-separated list such as 1,1.25,1.64)");
    }
    if (!std::isfinite(value)) {
      throw UsageError(option + ": entry " + std::to_string(values.size() + 1) + " is " + entry +
                       "; only finite numbers are allowed");
    }
    values.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

}  // namespace polyseg::cli
