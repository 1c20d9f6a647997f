// Embedding example: invert the moments of thesis Table 5.1 with the installed PolySeg::pbe.
// Exits 0 when both methods reproduce the table's nodes and weights to its digits.
#include <cmath>
#include <cstdio>
#include <vector>

#include "polyseg/pbe/pbe.hpp"

int main() {
  const std::vector<double> moments = {1.0, 1.2535, 1.6440, 2.2346};
  const double nodes[2] = {0.92, 1.47}, weights[2] = {0.394, 0.606};
  int failures = 0;
  for (auto method : {polyseg::pbe::InversionMethod::product_difference,
                      polyseg::pbe::InversionMethod::wheeler}) {
    polyseg::pbe::QuadratureInverter inverter(method);
    inverter.compute(moments, 2);
    if (inverter.info() != polyseg::pbe::InversionStatus::success || inverter.size() != 2) {
      std::printf("%s: %s (%s)\n", to_string(method), to_string(inverter.info()),
                  inverter.message());
      ++failures;
      continue;
    }
    for (int a = 0; a < 2; ++a) {
      std::printf("%s: xi_%d = %.4f mm, phi_%d = %.4f\n", to_string(method), a + 1,
                  inverter.nodes()[a], a + 1, inverter.weights()[a]);
      if (std::abs(inverter.nodes()[a] - nodes[a]) > 0.005 ||
          std::abs(inverter.weights()[a] - weights[a]) > 0.0005)
        ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
