#include <fstream>

#include "polyseg/dem/errors.hpp"
#include "polyseg/dem/postprocess.hpp"
#include "text_fields.hpp"

namespace polyseg::dem {

void read_psd_csv(const std::filesystem::path& file, std::vector<double>& diameters,
                  std::vector<double>& volume_fractions) {
  std::ifstream in(file);
  if (!in) throw InputFileError(file, 0, "cannot open the PSD file for reading");
  diameters.clear();
  volume_fractions.clear();
  std::string line;
  std::size_t number = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++number;
    const auto text = detail::trim(line);
    if (text.empty() || text.front() == '#') continue;
    const auto fields = detail::split(text, ",", false);
    if (!header_seen) {
      if (fields.size() != 2 || detail::trim(fields[0]) != "diameter_m" ||
          detail::trim(fields[1]) != "volume_fraction")
        throw InputFileError(
            file, number,
            "expected the header 'diameter_m,volume_fraction', found '" + std::string(text) + "'");
      header_seen = true;
      continue;
    }
    double diameter = 0.0, fraction = 0.0;
    if (fields.size() != 2 || !detail::parse_double(fields[0], diameter) ||
        !detail::parse_double(fields[1], fraction) || !(diameter > 0.0) || fraction < 0.0)
      throw InputFileError(
          file, number,
          "expected 'diameter_m,volume_fraction' with diameter > 0 and fraction >= 0, found '" +
              std::string(text) + "'");
    if (!diameters.empty() && !(diameter > diameters.back()))
      throw InputFileError(file, number, "diameters must be strictly increasing");
    diameters.push_back(diameter);
    volume_fractions.push_back(fraction);
  }
  if (diameters.empty()) throw InputFileError(file, number, "no size class in the PSD file");
}

}  // namespace polyseg::dem
