#pragma once
// Detection of the steady part of a time series (flow speed, layer mean diameter).
//
// A series is steady from t_k when the remainder [t_k, t_end] spans at least `min_duration`
// and its least-squares linear trend changes by at most `tolerance` over that remainder
// (|slope| (t_end - t_k) <= tolerance): fluctuations average out, a drift does not. The
// answer is the earliest such t_k, or none.
#include <optional>
#include <span>

namespace polyseg::dem {

std::optional<double> steady_state_time(std::span<const double> times,
                                        std::span<const double> values, double tolerance,
                                        double min_duration);

/// Least-squares slope of values over times (0 for fewer than two distinct times).
double trend_slope(std::span<const double> times, std::span<const double> values);

}  // namespace polyseg::dem
