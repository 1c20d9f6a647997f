// Moments of volume-based PSDs from size classes and particle samples (thesis Eq. 5.19).
#include "polyseg/pbe/moments.hpp"

#include <cmath>
#include <string>

#include "input_checks.hpp"

namespace polyseg::pbe {

namespace {

/// M_k = sum_i w_i d_i^k / sum_i w_i for k = 0..count-1; the caller checked the inputs.
std::vector<double> weighted_power_sums(std::span<const double> sizes,
                                        std::span<const double> weights, int count) {
  std::vector<double> moments(static_cast<std::size_t>(count), 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    total += weights[i];
    double power = weights[i];
    for (double& moment : moments) {
      moment += power;
      power *= sizes[i];
    }
  }
  for (double& moment : moments) moment /= total;
  return moments;
}

void require_same_size(const char* function, std::span<const double> diameters,
                       std::span<const double> other, const char* other_name) {
  if (other.size() != diameters.size())
    throw InputError(std::string(function) + ": " + other_name + " has " +
                     std::to_string(other.size()) + " entries but diameters has " +
                     std::to_string(diameters.size()) + "; allowed: the same number");
}

void require_overflow_free(const char* function, const std::vector<double>& moments) {
  for (std::size_t k = 0; k < moments.size(); ++k)
    if (!std::isfinite(moments[k]))
      throw InputError(std::string(function) + ": moment M_" + std::to_string(k) +
                       " overflows; allowed: sizes whose powers up to count - 1 are finite "
                       "(use a larger length unit)");
}

}  // namespace

std::vector<double> moments_from_classes(std::span<const double> diameters,
                                         std::span<const double> volume_fractions, int count) {
  constexpr const char* function = "moments_from_classes";
  detail::require_count(function, count, 1);
  if (diameters.empty())
    throw InputError(std::string(function) + ": diameters is empty; allowed: >= 1 size class");
  require_same_size(function, diameters, volume_fractions, "volume_fractions");
  detail::require_positive(function, "diameters", diameters);
  for (std::size_t i = 1; i < diameters.size(); ++i)
    if (!(diameters[i] > diameters[i - 1]))
      throw InputError(std::string(function) + ": " + detail::indexed("diameters", i) + " = " +
                       detail::format_number(diameters[i]) + " is not larger than " +
                       detail::indexed("diameters", i - 1) + " = " +
                       detail::format_number(diameters[i - 1]) +
                       "; allowed: strictly increasing class diameters");
  detail::require_non_negative(function, "volume_fractions", volume_fractions);
  double total = 0.0;
  for (double fraction : volume_fractions) total += fraction;
  if (!(total > 0.0))
    throw InputError(std::string(function) +
                     ": volume_fractions are all zero; allowed: non-negative fractions with a "
                     "positive sum");
  auto moments = weighted_power_sums(diameters, volume_fractions, count);
  require_overflow_free(function, moments);
  return moments;
}

std::vector<double> moments_from_samples(std::span<const double> diameters,
                                         std::span<const double> weights, int count) {
  constexpr const char* function = "moments_from_samples";
  detail::require_count(function, count, 1);
  if (diameters.empty())
    throw InputError(std::string(function) + ": diameters is empty; allowed: >= 1 particle");
  if (!weights.empty()) require_same_size(function, diameters, weights, "weights");
  detail::require_positive(function, "diameters", diameters);
  detail::require_non_negative(function, "weights", weights);
  // The volume density weights each particle by its volume, proportional to d^3.
  std::vector<double> volumes(diameters.size());
  double total = 0.0;
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    const double d = diameters[i];
    volumes[i] = (weights.empty() ? 1.0 : weights[i]) * d * d * d;
    total += volumes[i];
  }
  if (!std::isfinite(total))
    throw InputError(std::string(function) +
                     ": the total particle volume overflows; allowed: diameters whose cubes "
                     "sum to a finite number (use a larger length unit)");
  if (!(total > 0.0))
    throw InputError(std::string(function) +
                     ": the weights are all zero; allowed: non-negative weights with a positive "
                     "sum");
  auto moments = weighted_power_sums(diameters, volumes, count);
  require_overflow_free(function, moments);
  return moments;
}

std::vector<double> normalize_moments(std::span<const double> moments) {
  constexpr const char* function = "normalize_moments";
  if (moments.empty())
    throw InputError(std::string(function) + ": no moments given; allowed: M_0..M_{N-1}, N >= 1");
  detail::require_finite(function, "moments", moments);
  if (!(moments[0] > 0.0))
    throw InputError(std::string(function) + ": M_0 = " + detail::format_number(moments[0]) +
                     " is not positive; allowed: M_0 > 0");
  std::vector<double> normalized(moments.begin(), moments.end());
  for (double& moment : normalized) moment /= moments[0];
  normalized[0] = 1.0;
  return normalized;
}

}  // namespace polyseg::pbe
