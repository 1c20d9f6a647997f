#pragma once
// Conversions between moments, quadratures (phi, xi), weighted nodes (phi, sigma) and mean
// sizes. A quadrature is the n-point approximation of thesis Eq. 5.14,
// f_v ~ sum_a phi_a delta(xi - xi_a), whose moments are M_k = sum_a phi_a xi_a^k (Eq. 5.19).
#include <span>

namespace polyseg::pbe {

/// M_k = sum_a phi_a xi_a^k for k = 0..moments.size()-1 (Eq. 5.19). No allocation.
void moments_from_quadrature(std::span<const double> weights, std::span<const double> nodes,
                             std::span<double> moments);

/// sigma_a = phi_a xi_a.
void weighted_nodes(std::span<const double> weights, std::span<const double> nodes,
                    std::span<double> sigma);

/// xi_a = sigma_a / phi_a; where phi_a <= min_weight the node is undefined and `fallback`
/// is written instead (never NaN/Inf). Returns the number of nodes that used the fallback.
int nodes_from_weighted(std::span<const double> weights, std::span<const double> sigma,
                        std::span<double> nodes, double min_weight, double fallback);

/// Moment-averaged (volume-weighted mean) diameter d = M_1 / M_0 of thesis Eq. 2.50.
/// Throws InputError when M_0 <= 0 or fewer than two moments.
double mean_diameter(std::span<const double> moments);

/// Sauter-type ratio M_{k+1}/M_k, for the other mean sizes (k >= 0).
double moment_ratio(std::span<const double> moments, int k);

}  // namespace polyseg::pbe
