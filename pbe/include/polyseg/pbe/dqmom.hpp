#pragma once
// DQMOM source terms (thesis Eqs. 5.16-5.24, Appendix A.3-A.4).
//
// For n nodes with weights phi_a, nodes xi_a and chi_a = D phi_a grad(xi_a).grad(xi_a)
// (Eq. 5.22), the sources c^phi_a, c^sigma_a of the weight and weighted-node equations
// (Eqs. 5.17, 5.18) solve the 2n x 2n system of Eq. 5.20, k = 0..2n-1:
//   sum_a (1 - k) xi_a^k c^phi_a + k xi_a^(k-1) c^sigma_a = k (k - 1) sum_a chi_a xi_a^(k-2).
// The node source of Eq. 5.24 is c^xi_a = (c^sigma_a - xi_a c^phi_a + 2 psi_a) / phi_a with
// psi_a = D grad(phi_a).grad(xi_a).
//
// The system is solved in centred and scaled node coordinates, xi = centre + half eta with the
// extreme (cluster) nodes at eta = -1, 1 (the sources of phi are shift invariant,
// w = c^sigma - xi c^phi scales with half, chi with half^2). It is a confluent Vandermonde
// system, solved exactly in O(n^2) by the Hermite interpolation basis of the nodes (see
// dqmom.cpp; for n = 2 this is Eq. 5.21), which also gives the exact 1-norm condition number
// of the row-equilibrated 2n x 2n matrix (row k divided by max(1, k)).
//
// Close nodes (the rule; no separation gives zero sources unless a result would overflow):
//  - nodes closer than `merge_tolerance` times max(node spread, max |xi_a|) (or all equal) are
//    merged into clusters (weighted mean node, summed chi);
//  - then, while the condition number of the system of the m clusters exceeds 1 / `min_rcond`,
//    the closest pair of clusters is merged as well (a pair a scaled distance g apart has
//    condition ~ g^-3, so with the default 1e-14 this merges pairs closer than ~1e-4 of the
//    node range for n = 4, ~1e-3 for n = 8);
//  - the system of the remaining clusters is solved and each cluster's c^phi and c^sigma are
//    shared among its members in proportion to their (positive) weights; status `merged` if
//    any nodes were merged, else `solved`. One cluster gets zero sources.
// So nodes either merge or the solve is accurate: its Eq. 5.20 residual (relative to the
// magnitude of the terms) is <= 1e-13 for every separation from 1e-12 to 1 (tests), and the
// sources of an unmerged system are accurate to about condition x eps <= eps / min_rcond.
// min_rcond = 0 disables the second merge (the solve stays backward stable, but sources of
// nodes 1e-6..1e-4 apart are huge, ~chi / g^2, and cancel). Status `singular` (zero sources)
// is left only for results that would overflow. A node whose weight is <= `min_weight` gets
// c^xi = 0 (its node is undefined).
// Light nodes: a node whose weight is below `min_relative_weight` times the cell's M_0 (the
// sum of the weights; default eps = 2.2e-16, below which the weight does not change M_0 in
// double precision) is left out of the solve: its c^phi, c^sigma and c^xi are zero and the
// other m nodes solve Eq. 5.20 for rows k = 0..2m-1 (M_0 and M_1 stay conserved; light_nodes()
// counts them). Without it, c^xi = w / phi of such a node (w of the size of the other nodes'
// chi) overflows, e.g. for phi = 2e-300, and every source of the cell was zeroed as
// `singular` (issue 11). transport/ applies its own, larger light-node threshold before
// calling (transport_operator.hpp, "Light nodes"), so its calls never reach this one.
// Negative weights are invalid input (a quadrature weight is a volume fraction).
// Cost per call: O(n^2) for the sources, O(n^3) small operations for the condition number (per
// merge step in the rare ill-conditioned case).
#include <limits>
#include <span>

#include "polyseg/pbe/config.hpp"

namespace polyseg::pbe {

enum class DqmomStatus { solved, merged, singular, invalid_input };

/// Derivatives of the sources c^phi_a, c^sigma_a (DqmomSolver::derivatives): phi[a][j] and
/// sigma[a][j] for input j = b (the node xi_b) or n + b (chi_b). The sources do not depend on
/// the weights (Eq. 5.20 holds none) except through which nodes are light.
struct DqmomDerivatives {
  double phi[kMaxNodes][2 * kMaxNodes];
  double sigma[kMaxNodes][2 * kMaxNodes];
};
const char* to_string(DqmomStatus status);

class DqmomSolver {
 public:
  /// merge_tolerance: relative distance below which nodes merge; min_rcond: reciprocal of the
  /// largest condition number solved without merging further (0: no limit); min_weight: weight
  /// below which c^xi = 0; min_relative_weight: weight relative to the sum of the weights
  /// below which a node leaves the solve (0: never). Throws InputError unless
  /// merge_tolerance, min_rcond and min_relative_weight are in [0, 1) and min_weight is finite
  /// and >= 0.
  explicit DqmomSolver(double merge_tolerance = 1e-6, double min_rcond = 1e-14,
                       double min_weight = 1e-300,
                       double min_relative_weight = std::numeric_limits<double>::epsilon());

  /// psi may be empty (treated as zero). All spans of the same length n in [1, kMaxNodes].
  /// Never throws, never allocates. Invalid input (size mismatch, n out of range, NaN/Inf, a
  /// negative weight) gives status invalid_input, zero sources (size n, or 0 if n is out of
  /// range) and message() saying what is wrong.
  DqmomSolver& compute(std::span<const double> weights, std::span<const double> nodes,
                       std::span<const double> chi, std::span<const double> psi = {});

  /// compute(weights, nodes, chi) and the derivatives of its sources (an exact Jacobian's
  /// part, thesis Eq. 5.20 differentiated): for status solved by the implicit function
  /// theorem, A(xi) dc = d b(xi, chi) - dA(xi) c, solved with the LU of A in the centred and
  /// scaled node coordinates; merged: the sources are linear in chi for the clusters found, so
  /// d/d chi_b is the solve for chi = e_b, and d/d xi is left zero (the clustering is a
  /// regularisation of nodes closer than the merge tolerance, where the sources are not
  /// differentiable); singular, invalid input or light nodes: zero. Never allocates.
  DqmomSolver& derivatives(std::span<const double> weights, std::span<const double> nodes,
                           std::span<const double> chi, DqmomDerivatives& out);

  DqmomStatus info() const { return status_; }
  int size() const { return c_phi_.size(); }
  /// Views into this object, valid until the next compute().
  VectorView c_phi() const { return c_phi_.view(); }
  VectorView c_sigma() const { return c_sigma_.view(); }
  VectorView c_xi() const { return c_xi_.view(); }
  /// Nodes left out of the solve as light (see above).
  int light_nodes() const { return light_nodes_; }
  /// Empty unless invalid_input: which argument is wrong and what is allowed.
  const char* message() const { return message_; }
  /// 1-norm condition number of the (scaled, row-equilibrated, clustered) system; 1 for a
  /// single cluster, 0 after invalid input.
  double condition() const { return condition_; }
  /// Number of distinct node clusters the system was solved for.
  int clusters() const { return clusters_; }

 private:
  /// The solve of valid input without light nodes into c_phi_[0..n-1], c_sigma_, c_xi_.
  void solve(std::span<const double> weights, std::span<const double> nodes,
             std::span<const double> chi, std::span<const double> psi);
  /// Leaves the light nodes out of solve() (kept: indices of the others, ascending).
  void solve_without_light(std::span<const double> weights, std::span<const double> nodes,
                           std::span<const double> chi, std::span<const double> psi,
                           const int* kept, int count);
  /// Status singular with zero sources if any source is not finite.
  void zero_unless_finite();
  /// invalid_input with this message (printf-style).
  DqmomSolver& invalid(const char* format, int index, double value);
  /// n = 2 with two distinct nodes written out; false = take the general (clustering) path.
  bool two_distinct_nodes(std::span<const double> weights, std::span<const double> nodes,
                          std::span<const double> chi, std::span<const double> psi);

  double merge_tolerance_, min_rcond_, min_weight_, min_relative_weight_;
  DqmomStatus status_ = DqmomStatus::invalid_input;
  double condition_ = 0.0;
  int clusters_ = 0;
  int light_nodes_ = 0;
  NodeResult c_phi_, c_sigma_, c_xi_;
  char message_[128] = {};
};
// The layout must not depend on the consumer's SIMD flags (config.hpp).
static_assert(alignof(DqmomSolver) == alignof(double),
              "DqmomSolver: no members of flag-dependent alignment (Eigen fixed-size)");

/// Closed form of Eq. 5.21 for n = 2 (checked against the general solve in the tests).
void dqmom_two_node_closed_form(double xi1, double xi2, double chi1, double chi2, double& c_phi1,
                                double& c_sigma1);

}  // namespace polyseg::pbe
