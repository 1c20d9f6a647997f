// TransportOperator::add_advection and its step bound: conservative upwind-biased fluxes of
// phi_a and sigma_a with the bulk velocity and each node's segregation velocity (thesis
// Eqs. 5.17, 5.18), balanced so that the segregation fluxes through every face sum to zero
// over the nodes ("Mixture conservation" in transport_operator.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels.hpp"

namespace polyseg::transport {

template <class Visit>
void TransportOperator::for_each_face(std::span<const double> y, const FlowFields& flow,
                                      Visit&& visit) const {
  const int nx = grid_.nx();
  const int nz = grid_.nz();
  Face<double> face;
  for (int ix = 0; ix < nx; ++ix) {
    for (int j = 1; j < nz; ++j) {  // interior z faces; base and surface carry no flux
      const std::size_t left = grid_.index(ix, j - 1);
      const std::size_t right = grid_.index(ix, j);
      const std::size_t beyond_left = j >= 2 ? grid_.index(ix, j - 2) : left;
      const std::size_t beyond_right = j + 1 < nz ? grid_.index(ix, j + 1) : right;
      face_fluxes(cell_ref(y, beyond_left), cell_ref(y, left), cell_ref(y, right),
                  cell_ref(y, beyond_right), true, detail::face_mean(flow.velocity_z, left, right),
                  detail::z_face_shear_rate(flow, nz, ix, j, left, right),
                  detail::face_mean(flow.pressure, left, right), face);
      visit(left, right, 1.0 / grid_.dz(), face);
    }
  }
  if (nx == 1) return;               // a single column has no x faces
  for (int ix = 0; ix < nx; ++ix) {  // x face ix joins cells ix-1 and ix (periodic)
    const int il = (ix + nx - 1) % nx;
    const int ill = (ix + nx - 2) % nx;
    const int irr = (ix + 1) % nx;
    for (int j = 0; j < nz; ++j) {
      const std::size_t left = grid_.index(il, j);
      const std::size_t right = grid_.index(ix, j);
      face_fluxes(cell_ref(y, grid_.index(ill, j)), cell_ref(y, left), cell_ref(y, right),
                  cell_ref(y, grid_.index(irr, j)), false,
                  detail::face_mean(flow.velocity_x, left, right),
                  detail::face_mean(flow.shear_rate, left, right),
                  detail::face_mean(flow.pressure, left, right), face);
      visit(left, right, 1.0 / grid_.dx(), face);
    }
  }
}

void TransportOperator::add_advection(std::span<const double> y, const FlowFields& flow,
                                      std::span<double> ydot) const {
  check_sizes(y, flow, ydot, "add_advection");
  const bool moving =
      !segregation_->identically_zero() || !flow.velocity_x.empty() || !flow.velocity_z.empty();
  if (!moving) return;
  compute_nodes(y);
  const int n = nodes_;
  const std::size_t stride = layout_.cell_stride;
  const std::size_t op = layout_.offset_phi;
  const std::size_t os = layout_.offset_sigma;
  double* rate = ydot.data();
  for_each_face(
      y, flow,
      [&](std::size_t left, std::size_t right, double inverse_h, const Face<double>& face) {
        for (int a = 0; a < n; ++a) {
          const double f_phi = face.phi[a] * inverse_h;
          const double f_sigma = face.sigma[a] * inverse_h;
          rate[left * stride + op + a] -= f_phi;
          rate[right * stride + op + a] += f_phi;
          rate[left * stride + os + a] -= f_sigma;
          rate[right * stride + os + a] += f_sigma;
        }
      });
}

double TransportOperator::max_stable_explicit_step(std::span<const double> y,
                                                   const FlowFields& flow) const {
  check_sizes(y, flow, {}, "max_stable_explicit_step");
  compute_nodes(y);
  const int n = nodes_;
  std::vector<double>& outflow = workspace_.outflow;
  std::fill(outflow.begin(), outflow.end(), 0.0);
  for_each_face(
      y, flow,
      [&](std::size_t left, std::size_t right, double inverse_h, const Face<double>& face) {
        for (int a = 0; a < n; ++a) {
          outflow[left * n + a] += face.out_left[a] * inverse_h;
          outflow[right * n + a] += face.out_right[a] * inverse_h;
        }
      });
  const double fastest = *std::max_element(outflow.begin(), outflow.end());
  return fastest > 0.0 ? scheme_->info().cfl / fastest : std::numeric_limits<double>::infinity();
}

}  // namespace polyseg::transport
