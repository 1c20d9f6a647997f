// TransportOperator's exact Jacobian: the kernels of add_advection() and
// add_diffusion_and_sources() (kernels.hpp) run with dual numbers, one direction per unknown of
// the stencil they read, so that every branch the right-hand side takes (upwinding, the
// mixture balance, trust ramps, light nodes, the round-off rule of chi) is differentiated as
// it is evaluated. Per face, the advective fluxes read the face's two cells (four for a
// limited scheme) and its shear rate; per cell, diffusion and sources read the cell and its two
// neighbours, their diffusivities and through them their shear rates. Cost: one dual
// evaluation of each face and each cell, with 4n + 2 (8n + 2) and 6n + 3 directions.
#include <stdexcept>
#include <string>

#include "kernels.hpp"

namespace polyseg::transport {

namespace {

/// Up to `Slots` cells of a stencil as dual unknowns: slot s holds phi_a in direction
/// s 2n + a and sigma_a in s 2n + n + a, with its nodes and trust.
template <int Nodes, int N, int Slots>
struct DualStencil {
  Dual<N> phi[Slots][Nodes], sigma[Slots][Nodes], node[Slots][Nodes], trust[Slots][Nodes],
      blended[Slots][Nodes];
  std::size_t cell[Slots];
  int used = 0;

  /// Slot s holds cell c of state y (stride, offsets of phi and sigma) as the unknowns.
  void seed(int s, std::size_t c, std::span<const double> y, std::size_t stride,
            const std::size_t* offset) {
    cell[s] = c;
    const double* values = y.data() + c * stride;
    for (int a = 0; a < Nodes; ++a) {
      phi[s][a] = Dual<N>::variable(values[offset[0] + a], s * 2 * Nodes + a);
      sigma[s][a] = Dual<N>::variable(values[offset[1] + a], s * 2 * Nodes + Nodes + a);
    }
  }

  /// sink.state(row, ...) of `scale` times rate's derivatives along slot s's unknowns.
  void add_state(JacobianSink& sink, std::size_t row, const Dual<N>& rate, int s, double scale,
                 std::size_t stride, const std::size_t* offset) const {
    for (int k = 0; k < 2 * Nodes; ++k) {
      const double value = rate.d[s * 2 * Nodes + k];
      if (value != 0.0)
        sink.state(row, cell[s] * stride + offset[k / Nodes] + k % Nodes, scale * value);
    }
  }
};

}  // namespace

void TransportOperator::check_exact_jacobian(const char* caller) const {
  if (!exact_jacobian())
    throw std::invalid_argument(std::string("TransportOperator::") + caller +
                                ": the exact Jacobian needs a single column " + "(nx = 1, got " +
                                std::to_string(grid_.nx()) + ") and at most " +
                                std::to_string(kMaxExactJacobianNodes) + " nodes (got " +
                                std::to_string(nodes_) + "); use difference quotients there");
}

/// Calls body(std::integral_constant<int, n>) for n = 1..kMaxExactJacobianNodes.
template <class Body>
static void with_nodes(int n, Body&& body) {
  switch (n) {
    case 1:
      return body(std::integral_constant<int, 1>{});
    case 2:
      return body(std::integral_constant<int, 2>{});
    case 3:
      return body(std::integral_constant<int, 3>{});
    default:
      return body(std::integral_constant<int, 4>{});
  }
}

template <int Nodes, int Slots>
void TransportOperator::advection_jacobian(std::span<const double> y, const FlowFields& flow,
                                           JacobianSink& sink) const {
  const int nz = grid_.nz();
  const std::size_t stride = layout_.cell_stride;
  const std::size_t offset[2] = {layout_.offset_phi, layout_.offset_sigma};
  const bool wide = Slots > 2;  // a limited scheme reads the cells beyond the face's two
  const bool face_shear = !flow.shear_rate_z_faces.empty();
  constexpr int kSlots = Slots;
  constexpr int N = kSlots * 2 * Nodes + 2;  // + the face's shear rate (or its two cells')
  constexpr int kShear = kSlots * 2 * Nodes;
  DualStencil<Nodes, N, kSlots> stencil;
  const double inverse_h = 1.0 / grid_.dz();
  for (int j = 1; j < nz; ++j) {
    const std::size_t left = grid_.index(0, j - 1);
    const std::size_t right = grid_.index(0, j);
    const std::size_t beyond_left = wide && j >= 2 ? grid_.index(0, j - 2) : left;
    const std::size_t beyond_right = wide && j + 1 < nz ? grid_.index(0, j + 1) : right;
    // Slots: left, right, then the cells beyond (a repeated cell shares its slot).
    stencil.used = 0;
    const auto slot = [&](std::size_t c) {
      for (int s = 0; s < stencil.used; ++s)
        if (stencil.cell[s] == c) return s;
      const int s = stencil.used++;
      stencil.seed(s, c, y, stride, offset);
      cell_nodes(stencil.phi[s], stencil.sigma[s], stencil.node[s], stencil.trust[s],
                 stencil.blended[s]);
      return s;
    };
    const auto ref = [&](int s) {
      return CellRef<Dual<N>>{stencil.phi[s], stencil.sigma[s], stencil.node[s], stencil.trust[s]};
    };
    const int l = slot(left), r = slot(right), bl = slot(beyond_left), br = slot(beyond_right);
    Dual<N> shear;
    if (face_shear) {
      shear = Dual<N>::variable(flow.shear_rate_z_faces[j], kShear);
    } else {
      // The mean of the two cells' shear rates (operator_access.hpp, z_face_shear_rate).
      const double sl = detail::cell_value(flow.shear_rate, left);
      const double sr = detail::cell_value(flow.shear_rate, right);
      shear = 0.5 * (Dual<N>::variable(sl, kShear) + Dual<N>::variable(sr, kShear + 1));
    }
    Face<Dual<N>> face;
    face_fluxes(ref(bl), ref(l), ref(r), ref(br), true,
                Dual<N>(detail::face_mean(flow.velocity_z, left, right)), shear,
                detail::face_mean(flow.pressure, left, right), face);
    for (int a = 0; a < Nodes; ++a) {
      for (int part = 0; part < 2; ++part) {
        const Dual<N>& flux = part == 0 ? face.phi[a] : face.sigma[a];
        for (const auto& [cell, sign] :
             {std::pair{left, -inverse_h}, std::pair{right, inverse_h}}) {
          const std::size_t row = cell * stride + offset[part] + a;
          for (int s = 0; s < stencil.used; ++s)
            stencil.add_state(sink, row, flux, s, sign, stride, offset);
          if (face_shear) {
            if (flux.d[kShear] != 0.0)
              sink.face_shear_rate(row, static_cast<std::size_t>(j), sign * flux.d[kShear]);
          } else {
            if (flux.d[kShear] != 0.0) sink.cell_shear_rate(row, left, sign * flux.d[kShear]);
            if (flux.d[kShear + 1] != 0.0)
              sink.cell_shear_rate(row, right, sign * flux.d[kShear + 1]);
          }
        }
      }
    }
  }
}

template <int Nodes>
void TransportOperator::diffusion_and_sources_jacobian(std::span<const double> y,
                                                       const FlowFields& flow,
                                                       JacobianSink& sink) const {
  const int nz = grid_.nz();
  const std::size_t stride = layout_.cell_stride;
  const std::size_t offset[2] = {layout_.offset_phi, layout_.offset_sigma};
  constexpr int kSlots = 3;
  constexpr int N = kSlots * 2 * Nodes + kSlots;  // + the three cells' shear rates
  constexpr int kShear = kSlots * 2 * Nodes;
  const double inverse_dz2 = 1.0 / (grid_.dz() * grid_.dz());
  DualStencil<Nodes, N, kSlots> stencil;
  Dual<N> diffusivity[kSlots];
  for (int j = 0; j < nz; ++j) {
    // Slots 0, 1, 2: cells j - 1, j, j + 1 (those that exist).
    const int first = j > 0 ? 0 : 1;
    const int last = j + 1 < nz ? 2 : 1;
    for (int s = first; s <= last; ++s) {
      const std::size_t c = grid_.index(0, j + s - 1);
      stencil.seed(s, c, y, stride, offset);
      cell_nodes(stencil.phi[s], stencil.sigma[s], stencil.node[s], stencil.trust[s],
                 stencil.blended[s]);
      diffusivity[s] =
          closure_diffusivity(stencil.phi[s], stencil.blended[s],
                              Dual<N>::variable(detail::cell_value(flow.shear_rate, c), kShear + s),
                              detail::cell_value(flow.pressure, c));
    }
    const auto ref = [&](int s) {
      return CellRef<Dual<N>>{stencil.phi[s], stencil.sigma[s], stencil.node[s], stencil.trust[s]};
    };
    Dual<N> rate[2][Nodes];
    Dual<N> chi[Nodes];
    Dual<N> d_phi[Nodes], d_sigma[Nodes], chi_half[Nodes];
    // Face j - 1/2 (the cell is its right side) and j + 1/2 (its left side).
    for (int side = 0; side < 2; ++side) {
      const int neighbour = side == 0 ? 0 : 2;
      if (neighbour < first || neighbour > last) continue;
      const int l = side == 0 ? 0 : 1;
      const int r = l + 1;
      const Dual<N> k = 0.5 * (diffusivity[l] + diffusivity[r]) * inverse_dz2;
      if (!diffusion_face(ref(l), ref(r), k, dqmom_sources_, d_phi, d_sigma, chi_half)) continue;
      const double sign = side == 0 ? -1.0 : 1.0;
      for (int a = 0; a < Nodes; ++a) {
        rate[0][a] += sign * d_phi[a];
        rate[1][a] += sign * d_sigma[a];
        if (dqmom_sources_) chi[a] += chi_half[a];
      }
    }
    if (dqmom_sources_)
      cell_sources(stencil.phi[1], stencil.node[1], stencil.trust[1], chi, rate[0], rate[1],
                   static_cast<SourceStats*>(nullptr));
    for (int part = 0; part < 2; ++part)
      for (int a = 0; a < Nodes; ++a) {
        const std::size_t row = stencil.cell[1] * stride + offset[part] + a;
        const Dual<N>& r = rate[part][a];
        for (int s = first; s <= last; ++s) {
          stencil.add_state(sink, row, r, s, 1.0, stride, offset);
          if (r.d[kShear + s] != 0.0) sink.cell_shear_rate(row, stencil.cell[s], r.d[kShear + s]);
        }
      }
  }
}

void TransportOperator::add_advection_jacobian(std::span<const double> y, const FlowFields& flow,
                                               JacobianSink& sink) const {
  check_sizes(y, flow, {}, "add_advection_jacobian");
  check_exact_jacobian("add_advection_jacobian");
  with_nodes(nodes_, [&](auto nodes) {
    constexpr int n = decltype(nodes)::value;
    if (scheme_->info().order > 1) {
      advection_jacobian<n, 4>(y, flow, sink);
    } else {
      advection_jacobian<n, 2>(y, flow, sink);
    }
  });
}

void TransportOperator::add_diffusion_and_sources_jacobian(std::span<const double> y,
                                                           const FlowFields& flow,
                                                           JacobianSink& sink) const {
  check_sizes(y, flow, {}, "add_diffusion_and_sources_jacobian");
  check_exact_jacobian("add_diffusion_and_sources_jacobian");
  if (!has_diffusion()) return;
  with_nodes(nodes_, [&](auto nodes) {
    diffusion_and_sources_jacobian<decltype(nodes)::value>(y, flow, sink);
  });
}

}  // namespace polyseg::transport
