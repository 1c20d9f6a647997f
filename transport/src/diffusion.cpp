// TransportOperator::add_diffusion_and_sources: the remixing flux -D grad of phi_a and
// sigma_a and the DQMOM sources it generates (thesis Eqs. 5.17-5.22).
#include <algorithm>
#include <cmath>
#include <limits>

#include "operator_access.hpp"

namespace polyseg::transport {

namespace {
constexpr double kRoundOffJump = 4.0 * std::numeric_limits<double>::epsilon();
}  // namespace

void TransportOperator::compute_cell_diffusivity(std::span<const double> y,
                                                 const FlowFields& flow) const {
  for (std::size_t c = 0; c < grid_.cells(); ++c) {
    LocalState state;
    fill_state(state, y.data() + c * layout_.cell_stride + layout_.offset_phi,
               workspace_.blended_node.data() + c * nodes_, detail::cell_value(flow.shear_rate, c),
               detail::cell_value(flow.pressure, c));
    const double d = diffusivity_->compute(state);
    workspace_.diffusivity[c] = std::isfinite(d) && d > 0.0 ? d : 0.0;
  }
}

void TransportOperator::add_diffusion_and_sources(std::span<const double> y, const FlowFields& flow,
                                                  std::span<double> ydot) const {
  check_sizes(y, flow, ydot, "add_diffusion_and_sources");
  workspace_.source_stats = {};
  if (!has_diffusion()) return;  // D = 0: neither fluxes nor sources
  compute_nodes(y);
  compute_cell_diffusivity(y, flow);
  const int n = nodes_;
  const int nx = grid_.nx();
  const int nz = grid_.nz();
  const std::size_t stride = layout_.cell_stride;
  const std::size_t op = layout_.offset_phi;
  const std::size_t os = layout_.offset_sigma;
  const double* state = y.data();
  double* rate = ydot.data();
  const bool sources = dqmom_sources_;
  const double* node = workspace_.node.data();
  const double* trust = workspace_.trust.data();
  const double* diffusivity = workspace_.diffusivity.data();
  double* chi = workspace_.chi.data();
  SourceStats& stats = workspace_.source_stats;
  if (sources) std::fill(workspace_.chi.begin(), workspace_.chi.end(), 0.0);

  const auto face = [&](std::size_t left, std::size_t right, double inverse_h2) {
    const double k = 0.5 * (diffusivity[left] + diffusivity[right]) * inverse_h2;
    if (k == 0.0) return;
    for (int a = 0; a < n; ++a) {
      const double d_phi = k * (state[right * stride + op + a] - state[left * stride + op + a]);
      const double d_sigma = k * (state[right * stride + os + a] - state[left * stride + os + a]);
      rate[left * stride + op + a] += d_phi;
      rate[right * stride + op + a] -= d_phi;
      rate[left * stride + os + a] += d_sigma;
      rate[right * stride + os + a] -= d_sigma;
      if (sources) {
        // D_f |face gradient of xi_a|^2 weighted by the harmonic mean of the node's weights on
        // the two sides and by the smaller reliability of the two sizes; half goes to each
        // cell (the mean over its faces). A jump of a few ulp is round-off of sigma/phi, not a
        // gradient: it counts as zero, so a well-mixed state takes the no-source fast path.
        const double face_trust = std::min(trust[left * n + a], trust[right * n + a]);
        if (face_trust == 0.0) continue;
        const double xi_l = node[left * n + a];
        const double xi_r = node[right * n + a];
        const double jump = xi_r - xi_l;
        if (std::abs(jump) <= kRoundOffJump * std::max(std::abs(xi_l), std::abs(xi_r))) continue;
        const double phi_l = state[left * stride + op + a];
        const double phi_r = state[right * stride + op + a];
        const double weight = face_trust * 2.0 * phi_l * phi_r / (phi_l + phi_r);
        const double half = 0.5 * k * jump * jump * weight;
        chi[left * n + a] += half;
        chi[right * n + a] += half;
      }
    }
  };

  const double inverse_dz2 = 1.0 / (grid_.dz() * grid_.dz());
  for (int ix = 0; ix < nx; ++ix)
    for (int j = 1; j < nz; ++j) face(grid_.index(ix, j - 1), grid_.index(ix, j), inverse_dz2);
  if (nx > 1) {
    const double inverse_dx2 = 1.0 / (grid_.dx() * grid_.dx());
    for (int ix = 0; ix < nx; ++ix)
      for (int j = 0; j < nz; ++j)
        face(grid_.index((ix + nx - 1) % nx, j), grid_.index(ix, j), inverse_dx2);
  }
  if (!sources) return;

  for (std::size_t c = 0; c < grid_.cells(); ++c) {
    const double* cell_chi = chi + c * n;
    bool active = false;
    for (int a = 0; a < n; ++a) active = active || cell_chi[a] > 0.0;
    if (!active) {  // nodes equal to all neighbours' nodes: sources are exactly zero
      ++stats.cells_skipped;
      continue;
    }
    // Nodes whose size is not trusted (weight <= min_weight) stay out of the solve: their
    // placeholder size could sit next to a real node and make Eq. 5.20 arbitrarily
    // ill-conditioned. While a node is partly trusted the sources blend the solve with it
    // (weight = its trust) and without it, so they stay continuous in the state.
    // Light nodes (weight below min_relative_weight of the cell's M0) stay out the same way.
    int with[pbe::kMaxNodes], without[pbe::kMaxNodes];
    int n_with = 0, n_without = 0;
    double blend = 1.0;
    double cell_m0 = 0.0;
    for (int a = 0; a < n; ++a) cell_m0 += std::max(state[c * stride + op + a], 0.0);
    bool light = false;
    for (int a = 0; a < n; ++a) {
      const double participation = detail::source_participation(
          trust[c * n + a], state[c * stride + op + a], cell_m0, min_relative_weight_);
      light = light || participation < trust[c * n + a];
      if (participation <= 0.0) continue;
      with[n_with++] = a;
      if (participation >= 1.0) {
        without[n_without++] = a;
      } else {
        blend = std::min(blend, participation);
      }
    }
    if (light) ++stats.cells_light_node;
    add_sources(c, with, n_with, blend, state, rate);
    if (blend < 1.0) add_sources(c, without, n_without, 1.0 - blend, state, rate);
  }
}

void TransportOperator::add_sources(std::size_t cell, const int* nodes, int count, double scale,
                                    const double* state, double* rate) const {
  if (count < 2) return;  // one node carries no spread: rows k = 0, 1 give zero sources
  const int n = nodes_;
  const std::size_t base = cell * layout_.cell_stride;
  double phi[pbe::kMaxNodes], xi[pbe::kMaxNodes], chi[pbe::kMaxNodes];
  for (int i = 0; i < count; ++i) {
    phi[i] = state[base + layout_.offset_phi + nodes[i]];
    xi[i] = workspace_.node[cell * n + nodes[i]];
    chi[i] = workspace_.chi[cell * n + nodes[i]];
  }
  const auto size = static_cast<std::size_t>(count);
  pbe::DqmomSolver& solver = workspace_.dqmom;
  SourceStats& stats = workspace_.source_stats;
  solver.compute({phi, size}, {xi, size}, {chi, size});
  switch (solver.info()) {
    case pbe::DqmomStatus::solved:
      ++stats.cells_solved;
      break;
    case pbe::DqmomStatus::merged:
      ++stats.cells_merged;
      break;
    case pbe::DqmomStatus::singular:
      ++stats.cells_singular;
      return;
    case pbe::DqmomStatus::invalid_input:
      ++stats.cells_invalid;
      return;
  }
  const auto& c_phi = solver.c_phi();
  const auto& c_sigma = solver.c_sigma();
  for (int i = 0; i < count; ++i) {
    rate[base + layout_.offset_phi + nodes[i]] += scale * c_phi[i];
    rate[base + layout_.offset_sigma + nodes[i]] += scale * c_sigma[i];
    stats.max_abs_c_phi = std::max(stats.max_abs_c_phi, std::abs(c_phi[i]));
    stats.max_abs_c_sigma = std::max(stats.max_abs_c_sigma, std::abs(c_sigma[i]));
  }
  stats.max_condition = std::max(stats.max_condition, solver.condition());
}

}  // namespace polyseg::transport
