#include "support_option.hpp"

#include <sstream>

namespace polyseg::cli {

pbe::Support parse_support(const std::string& text) {
  if (text == "half-line") return pbe::Support::half_line();
  if (text == "real-line") return pbe::Support::real_line();
  if (text.rfind("interval:", 0) == 0) {
    std::vector<double> bounds = parse_number_list("--support interval", text.substr(9));
    if (bounds.size() != 2 || !(bounds[1] > bounds[0])) {
      throw UsageError("--support: interval needs two bounds a < b, e.g. interval:0,1");
    }
    return pbe::Support::interval(bounds[0], bounds[1]);
  }
  throw UsageError("--support: '" + text + "' is not one of half-line, real-line, interval:a,b");
}

std::string describe(const pbe::Support& support) {
  switch (support.kind) {
    case pbe::Support::Kind::real_line:
      return "(-inf, inf)";
    case pbe::Support::Kind::half_line:
      return "[0, inf)";
    case pbe::Support::Kind::interval: {
      std::ostringstream out;
      out << "[" << support.lower << ", " << support.upper << "]";
      return out.str();
    }
  }
  return "?";
}

}  // namespace polyseg::cli
