#include "polyseg/dem/steady.hpp"

#include <cmath>

#include "polyseg/dem/errors.hpp"

namespace polyseg::dem {

double trend_slope(std::span<const double> times, std::span<const double> values) {
  const std::size_t n = times.size();
  if (n < 2) return 0.0;
  double mean_t = 0.0, mean_v = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mean_t += times[i];
    mean_v += values[i];
  }
  mean_t /= static_cast<double>(n);
  mean_v /= static_cast<double>(n);
  double stt = 0.0, stv = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    stt += (times[i] - mean_t) * (times[i] - mean_t);
    stv += (times[i] - mean_t) * (values[i] - mean_v);
  }
  return stt > 0.0 ? stv / stt : 0.0;
}

std::optional<double> steady_state_time(std::span<const double> times,
                                        std::span<const double> values, double tolerance,
                                        double min_duration) {
  if (times.size() != values.size())
    throw SettingsError("steady_state_time: times and values differ in length");
  const std::size_t n = times.size();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double duration = times[n - 1] - times[k];
    if (duration < min_duration) break;
    const double slope = trend_slope(times.subspan(k), values.subspan(k));
    if (std::abs(slope) * duration <= tolerance) return times[k];
  }
  return std::nullopt;
}

}  // namespace polyseg::dem
