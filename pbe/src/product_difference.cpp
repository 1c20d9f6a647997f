// Gordon's product-difference algorithm (Gordon 1968; McGraw 1997). With P(i,0) = delta_i0,
// P(i,1) = (-1)^i eta_i and P(i,j) = P(0,j-1) P(i+1,j-2) - P(0,j-2) P(i+1,j-1), the
// continued-fraction coefficients are zeta_j = P(0,j+1) / (P(0,j) P(0,j-1)); then
// a_k = zeta_2k + zeta_2k+1 and b_k = zeta_2k-1 zeta_2k.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

#include "moment_space.hpp"

namespace polyseg::pbe::detail {

namespace {

/// floor(log2 |x|) for finite x != 0 from the IEEE exponent bits (ilogb without the call),
/// clamped so that power_of_two of it and of its negative are normal numbers.
int binary_exponent(double x) {
  const auto biased = static_cast<int>((std::bit_cast<std::uint64_t>(x) >> 52) & 0x7ff);
  return std::clamp(biased - 1023, -1022, 1022);
}

/// 2^e for e in [-1022, 1023], exactly.
double power_of_two(int e) {
  return std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52);
}

/// Two nodes (count = 4) in closed form, for interior moments: with eta_0 = 1,
/// zeta_1 = eta_1, B_3 = P(0,3) = eta_2 - eta_1^2, C = eta_1 eta_2 - eta_3,
/// B_4 = P(0,4) = -(B_3 eta_2 + eta_1 C), zeta_2 = B_3 / eta_1, zeta_3 = B_4 / (B_3 eta_1):
/// a_0 = zeta_1, b_1 = B_3, a_1 = zeta_2 + zeta_3. The operations are those of the general
/// loop in the same order (its power-of-two scaling is exact), so the results are identical.
/// False (nothing written) when a coefficient is at the boundary or breaks down, or a value
/// is not finite: the general loop then reports it.
bool two_node_product_difference(const ScaledMoments& moments, double tolerance, Recurrence& out) {
  const double eta1 = moments.eta[1], eta2 = moments.eta[2], eta3 = moments.eta[3];
  const double b1 = eta2 - eta1 * eta1;
  if (!(b1 > tolerance) || !(std::abs(eta1) > kProductDifferenceBreakdown)) return false;
  const double zeta2 = b1 / eta1;
  const double c = eta1 * eta2 - eta3;
  const double b4 = -(b1 * eta2) - eta1 * c;
  const double zeta3 = b4 / (b1 * eta1);
  const double a1 = zeta2 + zeta3;
  if (!std::isfinite(eta1) || !std::isfinite(zeta2) || !std::isfinite(a1)) return false;
  out.nodes = 2;
  out.b_count = 2;
  out.a[0] = eta1;
  out.a[1] = a1;
  out.b[0] = moments.eta[0];
  out.b[1] = b1;
  out.stop_index = -1;
  out.stop_value = 0.0;
  out.breakdown_index = -1;
  out.breakdown_value = 0.0;
  return true;
}

/// The P-matrix loop; Count > 0 fixes the number of moments at compile time (unrolled loops,
/// the same operations), Count = 0 takes it from the moments.
template <int Count>
void product_difference_loop(const ScaledMoments& moments, double tolerance, Recurrence& out) {
  const int count = Count > 0 ? Count : moments.count;
  out.nodes = 0;
  out.b_count = 1;
  out.b[0] = moments.eta[0];
  out.stop_index = -1;
  out.stop_value = 0.0;
  out.breakdown_index = -1;
  out.breakdown_value = 0.0;
  if (count < 2) return;

  std::array<double, kMaxMoments + 1> columns[3];
  double* older = columns[0].data();     // P(., j-2)
  double* previous = columns[1].data();  // P(., j-1)
  double* current = columns[2].data();   // P(., j)
  for (int i = 0; i <= count; ++i) older[i] = 0.0;
  older[0] = 1.0;
  for (int i = 0; i < count; ++i) previous[i] = (i % 2 == 0 ? 1.0 : -1.0) * moments.eta[i];
  previous[count] = 0.0;

  // Column j is stored divided by its scale s_j = s_{j-1} s_{j-2} sigma_j, with sigma_j the
  // power of two that brings P(0, j) to [1, 2): the Hankel-determinant-like entries would
  // otherwise under/overflow from n ~ 9 on. In these units (P' = P / s, B_j the bracket of
  // the recursion in P'), zeta_{j-1} = B_j(0) / (P'(0,j-1) P'(0,j-2)) and
  // b_k = sigma_2k B_2k+1(0) / (P'(0,2k-1)^2 P'(0,2k-2)). Scaling by powers of two is exact,
  // so the results are those of the unscaled algorithm wherever that does not under/overflow.
  std::array<double, kMaxMoments + 1> p0;     // P'(0, j)
  std::array<double, kMaxMoments + 1> sigma;  // sigma_j
  std::array<double, kMaxMoments> zeta;
  zeta[0] = 0.0;
  p0[0] = 1.0;
  p0[1] = previous[0];
  sigma[0] = sigma[1] = 1.0;
#pragma GCC unroll 16
  for (int j = 2; j <= count; ++j) {
    const double bracket = previous[0] * older[1] - older[0] * previous[1];
    const int index = j - 1;  // zeta_index is now available
    zeta[index] = bracket / (p0[j - 1] * p0[j - 2]);
    // The scale is folded into the two multipliers (exact: a power of two), one pass per column.
    const int exponent = bracket != 0.0 ? binary_exponent(bracket) : 0;
    sigma[j] = power_of_two(exponent);
    const double inverse = power_of_two(-exponent);
    const double head = previous[0] * inverse, older_head = older[0] * inverse;
    current[0] = bracket * inverse;
#pragma GCC unroll 16
    for (int i = 1; i <= count - j; ++i)
      current[i] = head * older[i + 1] - older_head * previous[i + 1];
    p0[j] = current[0];
    // (For an even index, b_k and a vanishing zeta_2k-1 are examined first, below.)
    if (index % 2 == 1 && !std::isfinite(zeta[index])) {
      out.breakdown_index = index;
      out.breakdown_value = zeta[index];
      out.nodes = index / 2;
      return;
    }
    if (index % 2 == 1) {
      const int k = (index - 1) / 2;
      out.a[k] = zeta[index - 1] + zeta[index];
      out.nodes = k + 1;
    } else {
      const int k = index / 2;
      // b_k = zeta_2k-1 zeta_2k = P(0,2k+1) / (P(0,2k-1)^2 P(0,2k-2)): no division by
      // P(0,2k), which vanishes when zeta_2k-1 does (scaled form above).
      const double b = sigma[j - 1] * bracket / (p0[j - 2] * p0[j - 2] * p0[j - 3]);
      out.b[k] = b;
      out.b_count = k + 1;
      if (!(b > tolerance)) {
        out.stop_index = index;
        out.stop_value = b;
        out.nodes = k;
        return;
      }
      if (!(std::abs(zeta[index - 1]) > kProductDifferenceBreakdown) && index + 1 < count) {
        out.breakdown_index = index - 1;
        out.breakdown_value = zeta[index - 1];
        out.nodes = k;
        return;
      }
      if (!std::isfinite(zeta[index])) {
        out.breakdown_index = index;
        out.breakdown_value = zeta[index];
        out.nodes = k;
        return;
      }
    }
    std::swap(older, previous);
    std::swap(previous, current);
  }
}

}  // namespace

void product_difference_recurrence(const ScaledMoments& moments, double tolerance,
                                   Recurrence& out) {
  // Two nodes in closed form, the hot counts (n = 3, 4 nodes) unrolled.
  if (moments.count == 4 && two_node_product_difference(moments, tolerance, out)) return;
  if (moments.count == 6)
    product_difference_loop<6>(moments, tolerance, out);
  else if (moments.count == 8)
    product_difference_loop<8>(moments, tolerance, out);
  else
    product_difference_loop<0>(moments, tolerance, out);
}

}  // namespace polyseg::pbe::detail
