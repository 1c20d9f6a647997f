// Exact moments of closed-form volume densities and the "name:p1,p2" parser.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "input_checks.hpp"
#include "polyseg/pbe/moments.hpp"

namespace polyseg::pbe {

namespace {

constexpr const char* kAcceptedForms =
    "accepted: normal:mean,sd | lognormal:mu,sigma | gamma:shape,scale | uniform:a,b | "
    "beta:alpha,beta | beta:alpha,beta,lower,upper";

const char* kind_name(Distribution::Kind kind) {
  switch (kind) {
    case Distribution::Kind::normal:
      return "normal";
    case Distribution::Kind::lognormal:
      return "lognormal";
    case Distribution::Kind::gamma:
      return "gamma";
    case Distribution::Kind::uniform:
      return "uniform";
    case Distribution::Kind::beta:
      return "beta";
  }
  return "unknown";
}

[[noreturn]] void reject(const char* function, const Distribution& d, const char* parameter,
                         double value, const char* allowed) {
  throw InputError(std::string(function) + ": " + kind_name(d.kind) + " parameter " + parameter +
                   " = " + detail::format_number(value) + " is invalid; allowed: " + allowed);
}

void validate(const char* function, const Distribution& d) {
  const auto finite = [&](const char* name, double value) {
    if (!std::isfinite(value)) reject(function, d, name, value, "a finite number");
  };
  const auto positive = [&](const char* name, double value) {
    if (!(value > 0.0) || !std::isfinite(value))
      reject(function, d, name, value, "a finite number > 0");
  };
  switch (d.kind) {
    case Distribution::Kind::normal:
      finite("mean", d.p1);
      positive("sd", d.p2);
      break;
    case Distribution::Kind::lognormal:
      finite("mu", d.p1);
      positive("sigma", d.p2);
      break;
    case Distribution::Kind::gamma:
      positive("shape", d.p1);
      positive("scale", d.p2);
      break;
    case Distribution::Kind::uniform:
      finite("a", d.p1);
      finite("b", d.p2);
      if (!(d.p2 > d.p1)) reject(function, d, "b", d.p2, "b > a");
      break;
    case Distribution::Kind::beta:
      positive("alpha", d.p1);
      positive("beta", d.p2);
      finite("lower", d.lower);
      finite("upper", d.upper);
      if (!(d.upper > d.lower)) reject(function, d, "upper", d.upper, "upper > lower");
      break;
  }
}

/// Raw moments of lower + (upper - lower) t from the moments of t (binomial expansion).
std::vector<double> affine_moments(const std::vector<double>& t_moments, double lower,
                                   double length) {
  std::vector<double> moments(t_moments.size(), 0.0);
  for (std::size_t k = 0; k < moments.size(); ++k) {
    double binomial = 1.0;  // C(k, j)
    for (std::size_t j = 0; j <= k; ++j) {
      moments[k] += binomial * std::pow(lower, static_cast<double>(k - j)) *
                    std::pow(length, static_cast<double>(j)) * t_moments[j];
      binomial = binomial * static_cast<double>(k - j) / static_cast<double>(j + 1);
    }
  }
  return moments;
}

}  // namespace

std::vector<double> distribution_moments(const Distribution& d, int count) {
  detail::require_count("distribution_moments", count, 1);
  validate("distribution_moments", d);
  const auto size = static_cast<std::size_t>(count);
  std::vector<double> moments(size, 1.0);
  switch (d.kind) {
    case Distribution::Kind::normal:
      // M_k = mean M_{k-1} + (k - 1) sd^2 M_{k-2}, from Stein's identity.
      for (std::size_t k = 1; k < size; ++k)
        moments[k] = d.p1 * moments[k - 1] +
                     (k >= 2 ? static_cast<double>(k - 1) * d.p2 * d.p2 * moments[k - 2] : 0.0);
      break;
    case Distribution::Kind::lognormal:
      for (std::size_t k = 1; k < size; ++k) {
        const double kk = static_cast<double>(k);
        moments[k] = std::exp(kk * d.p1 + 0.5 * kk * kk * d.p2 * d.p2);
      }
      break;
    case Distribution::Kind::gamma:
      // M_k = scale^k shape (shape + 1) ... (shape + k - 1).
      for (std::size_t k = 1; k < size; ++k)
        moments[k] = moments[k - 1] * d.p2 * (d.p1 + static_cast<double>(k - 1));
      break;
    case Distribution::Kind::uniform:
      // M_k = sum_j a^j b^(k-j) / (k + 1): no cancellation of b^(k+1) - a^(k+1) when a ~ b.
      for (std::size_t k = 1; k < size; ++k) {
        double sum = 0.0;
        for (std::size_t j = 0; j <= k; ++j)
          sum +=
              std::pow(d.p1, static_cast<double>(j)) * std::pow(d.p2, static_cast<double>(k - j));
        moments[k] = sum / static_cast<double>(k + 1);
      }
      break;
    case Distribution::Kind::beta: {
      // Moments of t ~ Beta(alpha, beta): prod_{i<k} (alpha + i) / (alpha + beta + i).
      for (std::size_t k = 1; k < size; ++k) {
        const double i = static_cast<double>(k - 1);
        moments[k] = moments[k - 1] * (d.p1 + i) / (d.p1 + d.p2 + i);
      }
      if (d.lower != 0.0 || d.upper != 1.0)
        moments = affine_moments(moments, d.lower, d.upper - d.lower);
      break;
    }
  }
  for (std::size_t k = 0; k < size; ++k)
    if (!std::isfinite(moments[k]))
      throw InputError("distribution_moments: " + std::string(kind_name(d.kind)) + " moment M_" +
                       std::to_string(k) +
                       " overflows; allowed: parameters whose moments up to count - 1 are "
                       "finite (use a larger length unit or fewer moments)");
  return moments;
}

Distribution parse_distribution(const std::string& text) {
  const auto fail = [&](const std::string& why) -> Distribution {
    throw InputError("parse_distribution: '" + text + "' " + why + "; " + kAcceptedForms);
  };
  const auto colon = text.find(':');
  if (colon == std::string::npos) return fail("has no ':' after the distribution name");
  const std::string name = text.substr(0, colon);
  Distribution d;
  if (name == "normal")
    d.kind = Distribution::Kind::normal;
  else if (name == "lognormal")
    d.kind = Distribution::Kind::lognormal;
  else if (name == "gamma")
    d.kind = Distribution::Kind::gamma;
  else if (name == "uniform")
    d.kind = Distribution::Kind::uniform;
  else if (name == "beta")
    d.kind = Distribution::Kind::beta;
  else
    return fail("names the unknown distribution '" + name + "'");

  std::vector<double> values;
  std::size_t start = colon + 1;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string field =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(field.c_str(), &end);
    if (field.empty() || end != field.c_str() + field.size() || errno == ERANGE)
      return fail("has the parameter '" + field + "', which is not a number");
    values.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  const bool beta_interval = d.kind == Distribution::Kind::beta && values.size() == 4;
  if (values.size() != 2 && !beta_interval)
    return fail("has " + std::to_string(values.size()) + " parameters");
  d.p1 = values[0];
  d.p2 = values[1];
  if (beta_interval) {
    d.lower = values[2];
    d.upper = values[3];
  }
  validate("parse_distribution", d);
  return d;
}

}  // namespace polyseg::pbe
