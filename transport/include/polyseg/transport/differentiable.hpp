#pragma once
// Closures written once, as a template of their scalar, and differentiated exactly by dual
// numbers (dual.hpp): derive a segregation velocity from DifferentiableSegregation<Closure>
// and give it
//   template <class T> void velocities(const BasicLocalState<T>& s, T* vx, T* vz) const;
// (write every node's vx[a] and vz[a]), or a diffusivity from DifferentiableDiffusivity<Closure>
// with
//   template <class T> T diffusivity(const BasicLocalState<T>& s) const;
// Use `using std::abs;` etc. before calling the math functions unqualified, so that the dual
// overloads are found. compute() evaluates the template in double; derivatives() evaluates it
// with one dual direction per local input (the weights, the nodes, the shear rate, the
// pressure), rebuilding the moments and M1/M0 from the weights and nodes as the transport
// operator does, so their dependence enters the derivatives.
#include <algorithm>
#include <type_traits>

#include "polyseg/transport/diffusivity.hpp"
#include "polyseg/transport/dual.hpp"
#include "polyseg/transport/segregation_velocity.hpp"

namespace polyseg::transport {

namespace detail {

/// Calls body(std::integral_constant<int, N>) with N = 2n + 2 dual directions for n <= 4 nodes
/// (so that small systems carry short derivative vectors) and the maximum otherwise.
template <class Body>
void with_local_directions(int nodes, Body&& body) {
  switch (nodes) {
    case 1:
      return body(std::integral_constant<int, local_input_count(1)>{});
    case 2:
      return body(std::integral_constant<int, local_input_count(2)>{});
    case 3:
      return body(std::integral_constant<int, local_input_count(3)>{});
    case 4:
      return body(std::integral_constant<int, local_input_count(4)>{});
    default:
      return body(std::integral_constant<int, kMaxLocalInputs>{});
  }
}

/// The dual local state of `state`: weights, nodes, shear rate and pressure seeded as the
/// independent inputs, the moments and M1/M0 recomputed from them.
template <int N>
BasicLocalState<Dual<N>> seeded_state(const LocalState& state, Dual<N>* phi, Dual<N>* xi) {
  const int n = state.nodes;
  BasicLocalState<Dual<N>> s;
  s.nodes = n;
  for (int a = 0; a < n; ++a) {
    phi[a] = Dual<N>::variable(state.weights[a], a);
    xi[a] = Dual<N>::variable(state.node_sizes[a], n + a);
  }
  s.weights = {phi, static_cast<std::size_t>(n)};
  s.node_sizes = {xi, static_cast<std::size_t>(n)};
  set_moments(s);
  s.shear_rate = Dual<N>::variable(state.shear_rate, 2 * n);
  s.pressure = Dual<N>::variable(state.pressure, 2 * n + 1);
  s.gravity = state.gravity;
  s.inclination = state.inclination;
  s.cos_inclination = state.cos_inclination;
  s.sin_inclination = state.sin_inclination;
  s.intrinsic_density = state.intrinsic_density;
  s.node_densities = state.node_densities;
  s.solid_fraction = state.solid_fraction;
  return s;
}

}  // namespace detail

template <class Closure>
class DifferentiableSegregation : public SegregationVelocity {
 public:
  void compute(const LocalState& state, std::span<double> velocity_x,
               std::span<double> velocity_z) const final {
    closure().velocities(state, velocity_x.data(), velocity_z.data());
  }

  void derivatives(const LocalState& state, SegregationDerivatives& out) const final {
    detail::with_local_directions(state.nodes, [&](auto directions) {
      constexpr int N = decltype(directions)::value;
      Dual<N> phi[pbe::kMaxNodes], xi[pbe::kMaxNodes], vx[pbe::kMaxNodes], vz[pbe::kMaxNodes];
      closure().velocities(detail::seeded_state<N>(state, phi, xi), vx, vz);
      const int inputs = local_input_count(state.nodes);
      for (int a = 0; a < state.nodes; ++a)
        for (int j = 0; j < inputs; ++j) {
          out.x[a][j] = vx[a].d[j];
          out.z[a][j] = vz[a].d[j];
        }
    });
  }

 private:
  const Closure& closure() const { return static_cast<const Closure&>(*this); }
};

template <class Closure>
class DifferentiableDiffusivity : public Diffusivity {
 public:
  double compute(const LocalState& state) const final { return closure().diffusivity(state); }

  void derivatives(const LocalState& state, double* gradient) const final {
    detail::with_local_directions(state.nodes, [&](auto directions) {
      constexpr int N = decltype(directions)::value;
      Dual<N> phi[pbe::kMaxNodes], xi[pbe::kMaxNodes];
      const Dual<N> d = closure().diffusivity(detail::seeded_state<N>(state, phi, xi));
      for (int j = 0; j < local_input_count(state.nodes); ++j) gradient[j] = d.d[j];
    });
  }

 private:
  const Closure& closure() const { return static_cast<const Closure&>(*this); }
};

}  // namespace polyseg::transport
