// Gauss nodes and weights of a 3 x 3 or 4 x 4 Jacobi matrix by bracketed root finding, the hot
// path of gauss_from_jacobi for n = 3, 4 (see moment_space.hpp). The implicit QL iteration is
// a chain of ~17 dependent square roots and divisions for n = 4; here the n roots are found
// independently and in lockstep (Eigen packet arithmetic over the roots), which removes that
// latency chain. Every result is certified by the checks below; an uncertified case returns
// false and the caller runs QL.
//
// 1. Brackets (Cuppen's tearing, the interlacing theorem of a rank-one update; Golub 1973):
//    T = D + rho v v^T, rho = sqrt(b_K) > 0 the off-diagonal between rows K-1 and K
//    (K = n / 2), v = e_{K-1} + e_K, D = diag(T1, T2) with rho taken off the two diagonal
//    entries it touches. The eigenvalues d_0 <= .. <= d_{n-1} of D (closed forms of the 1 x 1
//    and 2 x 2 blocks) interlace those of T: d_i <= lambda_i <= d_{i+1}, lambda_{n-1} <=
//    d_{n-1} + 2 rho. With z_j = rho (u_j)^2, u the components of v in the eigenbasis of D,
//    the secular function f(x) = 1 + sum_j z_j / (d_j - x) = (-1)^n p(x) / prod_j (d_j - x)
//    (p the characteristic polynomial of T) increases from -inf to +inf on each bracket.
// 2. Initial guess: the root of the model c - z_i / t + z_{i+1} / (W - t) (the two poles of
//    the bracket exactly, the others frozen at the midpoint, t = x - d_i, W the width).
// 3. Two Laguerre steps on p, directed to the root inside the bracket (for a polynomial with
//    real roots a Laguerre step never passes the next root in its direction), then Halley
//    steps (cubic convergence); p, p', p'' by the three-term recurrence, which is backward
//    stable, so the roots are as accurate as bisection on T itself.
// 4. Weights w_i = z_0^2 of the normalised eigenvector, from the twisted form of the
//    eigenvector (Parlett & Dhillon): with p_k the leading and q_k the trailing principal
//    minors of (x - T), the vector is z_k ~ p_k (forward) above and ~ q_{k+1} (backward) below
//    the twist index r = argmax_k |p_k q_{k+1}| (its largest component), which is what keeps
//    the weights accurate when an off-diagonal is tiny (a forward-only Christoffel sum,
//    w = 1 / sum_k p_k^2 / (b_1 .. b_k), loses them there):
//      w = beta_r q_{r+1}^2 / (F_r q_{r+1}^2 + H_r p_r^2),  beta_r = b_1 .. b_r,
//      F_r = sum_{k <= r} p_k^2 b_{k+1} .. b_r,  H_r = sum_{k > r} q_{k+1}^2 b_{r+1} .. b_k.
// 5. Certificate: no step clamped to its bracket and none stalled (the Newton step agrees with
//    the Halley step, which vanishes at a critical point of p), the last Halley step s small
//    enough that the cubic error 12 s^3 / g^2 (g the gap to the neighbouring roots) is below
//    eps ||T||, all weights positive and sum_i w_i = 1 to 1e-12 (which it is exactly for the
//    right roots). Otherwise two more Halley steps, then false.
// Measured against a long-double reference on random Jacobi matrices (tests/pbe/
// test_golub_welsch.cpp): node and weight errors no larger than those of QL; moment-like
// matrices are certified after the first round in ~94 %, after the second in > 99.99 %.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "moment_space.hpp"

namespace polyseg::pbe::detail {

namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
constexpr int kLaguerreSteps = 2;

template <int N>
using Lanes = Eigen::Array<double, N, 1>;

/// Eigenvalues lo <= hi of [[alpha, e], [e, beta]], e^2 = off2, and the squared first
/// components of their eigenvectors, written without cancellation ((r - |d|)(r + |d|) = e^2).
void symmetric_2x2(double alpha, double beta, double off2, double& lo, double& hi, double& first_lo,
                   double& first_hi) {
  const double mid = 0.5 * (alpha + beta);
  const double d = 0.5 * (alpha - beta);
  const double r = std::sqrt(d * d + off2);
  lo = mid - r;
  hi = mid + r;
  const double sum = r + std::abs(d);
  const double inverse = 1.0 / (2.0 * r * sum);
  const double large = sum * sum * inverse, small = off2 * inverse;
  first_lo = d >= 0.0 ? small : large;
  first_hi = d >= 0.0 ? large : small;
}

/// p = p(x), d = p'(x), s = p''(x) / 2 of the characteristic polynomial of the n x n Jacobi
/// matrix, for M lanes x.
template <int M>
void characteristic(const double* a, const double* b, int n, const Lanes<M>& x, Lanes<M>& p,
                    Lanes<M>& d, Lanes<M>& s) {
  Lanes<M> p_prev = Lanes<M>::Ones(), d_prev = Lanes<M>::Zero(), s_prev = Lanes<M>::Zero();
  p = x - a[0];
  d = Lanes<M>::Ones();
  s = Lanes<M>::Zero();
  for (int k = 1; k < n; ++k) {
    const Lanes<M> t = x - a[k];
    const Lanes<M> s_next = d + t * s - b[k] * s_prev;
    const Lanes<M> d_next = p + t * d - b[k] * d_prev;
    const Lanes<M> p_next = t * p - b[k] * p_prev;
    s_prev = s;
    s = s_next;
    d_prev = d;
    d = d_next;
    p_prev = p;
    p = p_next;
  }
}

/// The same for N lanes, two at a time (a packet each; four lanes at once would not fit the
/// sixteen vector registers of SSE2).
template <int N>
void characteristic(const double* a, const double* b, const Lanes<N>& x, Lanes<N>& p, Lanes<N>& d,
                    Lanes<N>& s) {
  for (int lane = 0; lane + 1 < N; lane += 2) {
    Lanes<2> pair_p, pair_d, pair_s;
    characteristic<2>(a, b, N, x.template segment<2>(lane), pair_p, pair_d, pair_s);
    p.template segment<2>(lane) = pair_p;
    d.template segment<2>(lane) = pair_d;
    s.template segment<2>(lane) = pair_s;
  }
  if constexpr (N % 2 == 1) {
    Lanes<1> last_p, last_d, last_s;
    characteristic<1>(a, b, N, x.template tail<1>(), last_p, last_d, last_s);
    p[N - 1] = last_p[0];
    d[N - 1] = last_d[0];
    s[N - 1] = last_s[0];
  }
}

template <int N>
class BracketedRoots {
 public:
  BracketedRoots(const double* a, const double* b) : a_(a), b_(b) {}

  bool solve(double* nodes, double* weights) {
    tear();
    initial_guess();
    for (int step = 0; step < kLaguerreSteps; ++step) laguerre();
    halley();
    if (certify(nodes, weights)) return true;
    halley();
    halley();
    return certify(nodes, weights);
  }

 private:
  static constexpr int K = N / 2;

  /// Poles d_j, their strengths z_j and the brackets [lo_i, hi_i] (step 1).
  void tear() {
    const double rho = std::sqrt(b_[K]);
    double upper[2], upper_u2[2], lower[2], lower_u2[2];
    if constexpr (K == 1) {
      upper[0] = a_[0] - rho;
      upper_u2[0] = 1.0;
      upper[1] = upper_u2[1] = 0.0;
    } else {
      // v touches the last row of the upper block: u^2 = squared last components.
      symmetric_2x2(a_[0], a_[1] - rho, b_[1], upper[0], upper[1], upper_u2[1], upper_u2[0]);
    }
    symmetric_2x2(a_[K] - rho, a_[K + 1], b_[K + 1], lower[0], lower[1], lower_u2[0], lower_u2[1]);
    int i = 0, j = 0;
    for (int o = 0; o < N; ++o) {
      const bool from_upper = j >= 2 || (i < K && upper[i] <= lower[j]);
      pole_[o] = from_upper ? upper[i] : lower[j];
      strength_[o] = rho * (from_upper ? upper_u2[i] : lower_u2[j]);
      i += from_upper;
      j += !from_upper;
    }
    lo_ = pole_;
    hi_.template head<N - 1>() = pole_.template tail<N - 1>();
    hi_[N - 1] = pole_[N - 1] + 2.0 * rho;
    strength_hi_.template head<N - 1>() = strength_.template tail<N - 1>();
    strength_hi_[N - 1] = 0.0;
    scale_ = std::max(std::abs(lo_[0]), std::abs(hi_[N - 1]));
    // On bracket i, prod_j (d_j - x) has the sign (-1)^(i+1); sign_ = (-1)^n times that.
    for (int r = 0; r < N; ++r) sign_[r] = (N + r + 1) % 2 == 0 ? 1.0 : -1.0;
  }

  /// Step 2: -c t^2 + (c W + z_lo + z_hi) t - z_lo W = 0 has one root in (0, W),
  /// t = 2 B / (A + S); with c = cn / cd (no division until the last line).
  void initial_guess() {
    const Lanes<N> width = hi_ - lo_;
    const Lanes<N> mid = lo_ + 0.5 * width;
    Lanes<N> p_prev = Lanes<N>::Ones(), p = mid - a_[0];
    for (int k = 1; k < N; ++k) {
      const Lanes<N> next = (mid - a_[k]) * p - b_[k] * p_prev;
      p_prev = p;
      p = next;
    }
    Lanes<N> product = pole_[0] - mid;
    for (int j = 1; j < N; ++j) product *= pole_[j] - mid;
    constexpr double parity = N % 2 == 0 ? 1.0 : -1.0;
    // f(mid) = parity p / product; c = f(mid) + 2 (z_lo - z_hi) / W.
    const Lanes<N> cn = parity * p * width + 2.0 * (strength_ - strength_hi_) * product;
    const Lanes<N> cd = product * width;
    const Lanes<N> an = cn * width + (strength_ + strength_hi_) * cd;  // A cd
    const Lanes<N> b = strength_ * width;
    const Lanes<N> sn = (an.square() - 4.0 * b * cn * cd).abs().sqrt();  // S |cd|
    // sign(cd) = sign(product) = parity sign_
    x_ = (lo_ + 2.0 * b * cd / (an + parity * sign_ * sn)).max(lo_).min(hi_);
  }

  /// Step 3, Laguerre: x - n p / (p' +- sqrt((n-1)((n-1) p'^2 - n p p''))), the sign choosing
  /// the direction in which f(x) says the root lies: sign(f) sign(p) = sign_.
  void laguerre() {
    Lanes<N> p, d, s;
    characteristic<N>(a_, b_, x_, p, d, s);
    const Lanes<N> root = ((N - 1) * ((N - 1) * d.square() - 2.0 * N * s * p)).abs().sqrt();
    x_ = (x_ - N * p / (d + sign_ * root)).max(lo_).min(hi_);
  }

  /// Step 3, Halley: x - p p' / (p'^2 - p p'' / 2). Records the step and the stall measure
  /// |p| - (2 |step| + 8 eps ||T||) |p'| (positive when the Newton step p / p' is much longer
  /// than the Halley step), or +inf when the step was clamped to the bracket.
  void halley() {
    Lanes<N> p, d, s;
    characteristic<N>(a_, b_, x_, p, d, s);
    const Lanes<N> next = x_ - p * d / (d.square() - p * s);
    const Lanes<N> bounded = next.max(lo_).min(hi_);
    stall_ = p.abs() - (2.0 * (next - x_).abs() + 8.0 * kEpsilon * scale_) * d.abs();
    stall_ = stall_.max((bounded - next).abs() * std::numeric_limits<double>::max());
    step_ = bounded - x_;
    x_ = bounded;
  }

  /// Steps 4 and 5; writes nodes and weights and returns whether they are certified.
  bool certify(double* nodes, double* weights) const {
    Lanes<N> p[N], q[N + 1];  // p_k(x) leading (k < N), q_k(x) trailing principal minors
    p[0] = Lanes<N>::Ones();
    p[1] = x_ - a_[0];
    for (int k = 1; k + 1 < N; ++k) p[k + 1] = (x_ - a_[k]) * p[k] - b_[k] * p[k - 1];
    q[N] = Lanes<N>::Ones();
    q[N - 1] = x_ - a_[N - 1];
    for (int k = N - 2; k >= 1; --k) q[k] = (x_ - a_[k]) * q[k + 1] - b_[k + 1] * q[k + 2];
    Lanes<N> forward = Lanes<N>::Ones(), backward[N];
    backward[N - 1] = Lanes<N>::Zero();
    for (int r = N - 2; r >= 0; --r)
      backward[r] = b_[r + 1] * (q[r + 2].square() + backward[r + 1]);
    // Candidates for every twist index r; the per-lane choice is the largest |p_r q_{r+1}|.
    Lanes<N> best = q[1].abs(), numerator = q[1].square();
    Lanes<N> denominator = numerator + backward[0];
    double beta = 1.0;
    for (int r = 1; r < N; ++r) {
      beta *= b_[r];
      forward = forward * b_[r] + p[r].square();
      const Lanes<N> size = (p[r] * q[r + 1]).abs();
      const Lanes<N> q2 = q[r + 1].square();
      const Lanes<N> candidate_denominator = forward * q2 + backward[r] * p[r].square();
      for (int i = 0; i < N; ++i) {
        const bool better = size[i] > best[i];
        best[i] = better ? size[i] : best[i];
        numerator[i] = better ? beta * q2[i] : numerator[i];
        denominator[i] = better ? candidate_denominator[i] : denominator[i];
      }
    }
    const Lanes<N> w = numerator / denominator;
    Lanes<N> gap;
    gap[0] = x_[1] - x_[0];
    gap[N - 1] = x_[N - 1] - x_[N - 2];
    for (int i = 1; i + 1 < N; ++i) gap[i] = std::min(x_[i] - x_[i - 1], x_[i + 1] - x_[i]);
    const Lanes<N> cubic_error = 12.0 * step_.abs().cube();
    for (int i = 0; i < N; ++i) {
      nodes[i] = x_[i];
      weights[i] = w[i];
    }
    return (gap > 0.0).all() && (cubic_error <= kEpsilon * scale_ * gap.square()).all() &&
           (stall_ <= 0.0).all() && (w > 0.0).all() && std::abs(w.sum() - 1.0) <= 1e-12;
  }

  const double* a_;
  const double* b_;
  Lanes<N> pole_, strength_, strength_hi_, lo_, hi_, sign_, x_, step_, stall_;
  double scale_ = 0.0;
};

}  // namespace

bool few_node_gauss(const double* a, const double* b, int n, double* nodes, double* weights) {
  if (n == 3) return BracketedRoots<3>(a, b).solve(nodes, weights);
  if (n == 4) return BracketedRoots<4>(a, b).solve(nodes, weights);
  return false;
}

}  // namespace polyseg::pbe::detail
