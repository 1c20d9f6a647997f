#pragma once
// Moments of a volume-based particle-size distribution (PSD).
//
// The moments are those of the void-free volume density function f_v(xi) of thesis Eq. 5.19:
// M_k = \int xi^k f_v(xi) dxi, with M_0 = 1 after normalisation. All functions throw
// InputError on malformed input (NaN/Inf, negative or unsorted sizes, negative fractions,
// count < 1).
#include <span>
#include <string>
#include <vector>

namespace polyseg::pbe {

/// Moments M_0..M_{count-1} of a PSD given as size classes, as from a sieve analysis:
/// class diameters (strictly increasing, > 0) with the volume (mass) fraction in each class.
/// The fractions need not sum to one; the result is normalised to M_0 = 1.
std::vector<double> moments_from_classes(std::span<const double> diameters,
                                         std::span<const double> volume_fractions, int count);

/// Moments of the volume-based PSD of a particle sample (e.g. DEM output): each particle
/// contributes its volume (proportional to d^3) times its optional multiplicity `weights`
/// (empty = all ones). Normalised to M_0 = 1.
std::vector<double> moments_from_samples(std::span<const double> diameters,
                                         std::span<const double> weights, int count);

/// Closed-form distributions of the volume density, parameters as in their usual definitions.
struct Distribution {
  enum class Kind { normal, lognormal, gamma, uniform, beta };
  Kind kind = Kind::normal;
  /// normal: mean, standard deviation; lognormal: mu, sigma of ln(xi); gamma: shape k,
  /// scale theta; uniform: a, b; beta: alpha, beta on [0, 1] scaled to [lower, upper].
  double p1 = 0.0;
  double p2 = 1.0;
  double lower = 0.0;
  double upper = 1.0;
};

/// Exact raw moments M_0..M_{count-1} (M_0 = 1) of a closed-form distribution; throws on
/// parameters outside their allowed range (e.g. sigma <= 0, b <= a).
std::vector<double> distribution_moments(const Distribution& distribution, int count);

/// Parses "name:p1,p2" (e.g. "lognormal:0.2,0.3", "beta:2,5" or "beta:2,5,0.5,2" with the
/// interval last); throws InputError naming the accepted forms.
Distribution parse_distribution(const std::string& text);

/// Divides every moment by M_0 (void-free moments, thesis Eq. 5.19). Throws if M_0 <= 0 or
/// any moment is not finite.
std::vector<double> normalize_moments(std::span<const double> moments);

}  // namespace polyseg::pbe
