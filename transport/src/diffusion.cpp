// TransportOperator::add_diffusion_and_sources: the remixing flux -D grad of phi_a and
// sigma_a and the DQMOM sources it generates (thesis Eqs. 5.17-5.22).
#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels.hpp"

namespace polyseg::transport {

void TransportOperator::compute_cell_diffusivity(std::span<const double> y,
                                                 const FlowFields& flow) const {
  if (diffusivity_->independent_of_state()) {
    const double d = closure_diffusivity(
        y.data() + layout_.offset_phi, workspace_.blended_node.data(),
        detail::cell_value(flow.shear_rate, 0), detail::cell_value(flow.pressure, 0));
    std::fill(workspace_.diffusivity.begin(), workspace_.diffusivity.end(), d);
    return;
  }
  for (std::size_t c = 0; c < grid_.cells(); ++c)
    workspace_.diffusivity[c] = closure_diffusivity(
        y.data() + c * layout_.cell_stride + layout_.offset_phi,
        workspace_.blended_node.data() + c * nodes_, detail::cell_value(flow.shear_rate, c),
        detail::cell_value(flow.pressure, c));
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
  double* rate = ydot.data();
  const bool sources = dqmom_sources_;
  const double* diffusivity = workspace_.diffusivity.data();
  double* chi = workspace_.chi.data();
  if (sources) std::fill(workspace_.chi.begin(), workspace_.chi.end(), 0.0);

  const auto face = [&](std::size_t left, std::size_t right, double inverse_h2) {
    double d_phi[pbe::kMaxNodes], d_sigma[pbe::kMaxNodes], chi_half[pbe::kMaxNodes];
    const double k = 0.5 * (diffusivity[left] + diffusivity[right]) * inverse_h2;
    if (!diffusion_face(cell_ref(y, left), cell_ref(y, right), k, sources, d_phi, d_sigma,
                        chi_half))
      return;
    for (int a = 0; a < n; ++a) {
      rate[left * stride + op + a] += d_phi[a];
      rate[right * stride + op + a] -= d_phi[a];
      rate[left * stride + os + a] += d_sigma[a];
      rate[right * stride + os + a] -= d_sigma[a];
      if (sources) {
        chi[left * n + a] += chi_half[a];
        chi[right * n + a] += chi_half[a];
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
  for (std::size_t c = 0; c < grid_.cells(); ++c)
    cell_sources(y.data() + c * stride + op, workspace_.node.data() + c * n,
                 workspace_.trust.data() + c * n, chi + c * n, rate + c * stride + op,
                 rate + c * stride + os, &workspace_.source_stats);
}

}  // namespace polyseg::transport
