// Wheeler's algorithm (Wheeler 1974; Gautschi 2004, Sec. 2.1.7) with ordinary moments:
// sigma_{k,l} = sigma_{k-1,l+1} - a_{k-1} sigma_{k-1,l} - b_{k-1} sigma_{k-2,l},
// a_k = sigma_{k,k+1} / sigma_{k,k} - sigma_{k-1,k} / sigma_{k-1,k-1},
// b_k = sigma_{k,k} / sigma_{k-1,k-1}. It is stable on centred, scaled moments.
#include <utility>

#include "moment_space.hpp"

namespace polyseg::pbe::detail {

namespace {

/// Count > 0 fixes the number of moments at compile time (unrolled loops, the same
/// operations); Count = 0 takes it from the moments.
template <int Count>
void wheeler_loop(const ScaledMoments& moments, double tolerance, Recurrence& out) {
  const int count = Count > 0 ? Count : moments.count;
  out.nodes = 0;
  out.b_count = 1;
  out.b[0] = moments.eta[0];
  out.stop_index = -1;
  out.stop_value = 0.0;
  out.breakdown_index = -1;
  out.breakdown_value = 0.0;
  if (count < 2) return;

  std::array<double, kMaxMoments> rows[3];
  double* older = rows[0].data();     // sigma_{k-2, .}
  double* previous = rows[1].data();  // sigma_{k-1, .}
  double* current = rows[2].data();   // sigma_{k, .}
  for (int l = 0; l < count; ++l) {
    older[l] = 0.0;
    previous[l] = moments.eta[l];
  }
  out.a[0] = moments.eta[1];  // eta_0 = 1
  out.nodes = 1;
  double inv_previous_diagonal = 1.0;  // 1 / sigma_{k-1,k-1}
#pragma GCC unroll 16
  for (int k = 1; 2 * k <= count - 1; ++k) {
#pragma GCC unroll 16
    for (int l = k; l <= count - 1 - k; ++l)
      current[l] = previous[l + 1] - out.a[k - 1] * previous[l] - out.b[k - 1] * older[l];
    const double b = current[k] * inv_previous_diagonal;
    out.b[k] = b;
    out.b_count = k + 1;
    if (!(b > tolerance)) {
      out.stop_index = 2 * k;
      out.stop_value = b;
      out.nodes = k;
      return;
    }
    if (2 * k + 1 > count - 1) return;
    const double inv_diagonal = 1.0 / current[k];
    out.a[k] = current[k + 1] * inv_diagonal - previous[k] * inv_previous_diagonal;
    inv_previous_diagonal = inv_diagonal;
    out.nodes = k + 1;
    std::swap(older, previous);
    std::swap(previous, current);
  }
}

}  // namespace

void wheeler_recurrence(const ScaledMoments& moments, double tolerance, Recurrence& out) {
  // The hot counts (n = 3, 4 nodes) unrolled.
  if (moments.count == 6)
    wheeler_loop<6>(moments, tolerance, out);
  else if (moments.count == 8)
    wheeler_loop<8>(moments, tolerance, out);
  else
    wheeler_loop<0>(moments, tolerance, out);
}

}  // namespace polyseg::pbe::detail
