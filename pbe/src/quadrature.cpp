#include "polyseg/pbe/quadrature.hpp"

#include <cmath>
#include <string>

#include "polyseg/pbe/errors.hpp"

namespace polyseg::pbe {

void moments_from_quadrature(std::span<const double> weights, std::span<const double> nodes,
                             std::span<double> moments) {
  for (double& m : moments) m = 0.0;
  for (std::size_t a = 0; a < weights.size(); ++a) {
    double power = weights[a];
    for (double& m : moments) {
      m += power;
      power *= nodes[a];
    }
  }
}

void weighted_nodes(std::span<const double> weights, std::span<const double> nodes,
                    std::span<double> sigma) {
  for (std::size_t a = 0; a < weights.size(); ++a) sigma[a] = weights[a] * nodes[a];
}

int nodes_from_weighted(std::span<const double> weights, std::span<const double> sigma,
                        std::span<double> nodes, double min_weight, double fallback) {
  int fallbacks = 0;
  for (std::size_t a = 0; a < weights.size(); ++a) {
    if (weights[a] > min_weight) {
      nodes[a] = sigma[a] / weights[a];
    } else {
      nodes[a] = fallback;
      ++fallbacks;
    }
  }
  return fallbacks;
}

double moment_ratio(std::span<const double> moments, int k) {
  if (k < 0 || static_cast<std::size_t>(k) + 1 >= moments.size())
    throw InputError("moment_ratio: needs moments M_0..M_" + std::to_string(k + 1) + ", got " +
                     std::to_string(moments.size()) + " moments (k must be >= 0)");
  if (!(moments[k] > 0.0) || !std::isfinite(moments[k + 1]))
    throw InputError("moment_ratio: M_" + std::to_string(k) + " = " + std::to_string(moments[k]) +
                     " must be positive and M_" + std::to_string(k + 1) + " finite");
  return moments[k + 1] / moments[k];
}

double mean_diameter(std::span<const double> moments) {
  return moment_ratio(moments, 0);
}

}  // namespace polyseg::pbe
