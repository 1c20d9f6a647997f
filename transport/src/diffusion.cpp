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
               xi_.data() + c * nodes_, detail::cell_value(flow.shear_rate, c),
               detail::cell_value(flow.pressure, c));
    const double d = diffusivity_->compute(state);
    cell_diffusivity_[c] = std::isfinite(d) && d > 0.0 ? d : 0.0;
  }
}

void TransportOperator::add_diffusion_and_sources(std::span<const double> y, const FlowFields& flow,
                                                  std::span<double> ydot) const {
  check_sizes(y, flow, ydot, "add_diffusion_and_sources");
  source_stats_ = {};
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
  if (sources) std::fill(chi_.begin(), chi_.end(), 0.0);

  const auto face = [&](std::size_t left, std::size_t right, double inverse_h2) {
    const double k = 0.5 * (cell_diffusivity_[left] + cell_diffusivity_[right]) * inverse_h2;
    if (k == 0.0) return;
    for (int a = 0; a < n; ++a) {
      const double d_phi = k * (state[right * stride + op + a] - state[left * stride + op + a]);
      const double d_sigma = k * (state[right * stride + os + a] - state[left * stride + os + a]);
      rate[left * stride + op + a] += d_phi;
      rate[right * stride + op + a] -= d_phi;
      rate[left * stride + os + a] += d_sigma;
      rate[right * stride + os + a] -= d_sigma;
      if (sources && valid_[left * n + a] && valid_[right * n + a]) {
        // Half of D_f |face gradient of xi_a|^2 goes to each cell (mean over its faces).
        // A jump of a few ulp is round-off of sigma/phi, not a gradient: it counts as zero,
        // so a well-mixed state takes the no-source fast path.
        const double xi_l = xi_[left * n + a];
        const double xi_r = xi_[right * n + a];
        const double jump = xi_r - xi_l;
        if (std::abs(jump) <= kRoundOffJump * std::max(std::abs(xi_l), std::abs(xi_r))) continue;
        const double g2 = 0.5 * k * jump * jump;
        chi_[left * n + a] += g2;
        chi_[right * n + a] += g2;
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
    const double* phi = state + c * stride + op;
    double* chi = chi_.data() + c * n;
    bool active = false;
    for (int a = 0; a < n; ++a) {
      chi[a] *= phi[a];  // chi_a = phi_a * mean of D |face gradient of xi_a|^2
      active = active || chi[a] > 0.0;
    }
    if (!active) {  // nodes equal to all neighbours' nodes: sources are exactly zero
      ++source_stats_.cells_skipped;
      continue;
    }
    const auto count = static_cast<std::size_t>(n);
    solver_.compute({phi, count}, {xi_.data() + c * n, count}, {chi, count});
    switch (solver_.info()) {
      case pbe::DqmomStatus::solved:
        ++source_stats_.cells_solved;
        break;
      case pbe::DqmomStatus::merged:
        ++source_stats_.cells_merged;
        break;
      case pbe::DqmomStatus::singular:
        ++source_stats_.cells_singular;
        continue;
      case pbe::DqmomStatus::invalid_input:
        ++source_stats_.cells_invalid;
        continue;
    }
    const auto& c_phi = solver_.c_phi();
    const auto& c_sigma = solver_.c_sigma();
    for (int a = 0; a < n; ++a) {
      rate[c * stride + op + a] += c_phi[a];
      rate[c * stride + os + a] += c_sigma[a];
      source_stats_.max_abs_c_phi = std::max(source_stats_.max_abs_c_phi, std::abs(c_phi[a]));
      source_stats_.max_abs_c_sigma = std::max(source_stats_.max_abs_c_sigma, std::abs(c_sigma[a]));
    }
    source_stats_.max_condition = std::max(source_stats_.max_condition, solver_.condition());
  }
}

}  // namespace polyseg::transport
