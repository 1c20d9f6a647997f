#pragma once
// Forward-mode derivatives for manufactured solutions: a value with its first derivatives in
// x, z, t and second derivatives in x and z, propagated exactly through +, -, *, sin, cos.
#include <cmath>

namespace polyseg::transport::testing {

struct Jet {
  double v = 0, x = 0, z = 0, t = 0, xx = 0, zz = 0;

  static Jet constant(double value) { return {value, 0, 0, 0, 0, 0}; }
  static Jet variable_x(double value) { return {value, 1, 0, 0, 0, 0}; }
  static Jet variable_z(double value) { return {value, 0, 1, 0, 0, 0}; }
  static Jet variable_t(double value) { return {value, 0, 0, 1, 0, 0}; }
};

inline Jet operator+(Jet a, Jet b) {
  return {a.v + b.v, a.x + b.x, a.z + b.z, a.t + b.t, a.xx + b.xx, a.zz + b.zz};
}
inline Jet operator-(Jet a, Jet b) {
  return {a.v - b.v, a.x - b.x, a.z - b.z, a.t - b.t, a.xx - b.xx, a.zz - b.zz};
}
inline Jet operator*(Jet a, Jet b) {
  return {a.v * b.v,
          a.x * b.v + a.v * b.x,
          a.z * b.v + a.v * b.z,
          a.t * b.v + a.v * b.t,
          a.xx * b.v + 2 * a.x * b.x + a.v * b.xx,
          a.zz * b.v + 2 * a.z * b.z + a.v * b.zz};
}
inline Jet operator*(double s, Jet a) {
  return {s * a.v, s * a.x, s * a.z, s * a.t, s * a.xx, s * a.zz};
}
inline Jet operator+(double s, Jet a) {
  return Jet::constant(s) + a;
}

inline Jet sin(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {s, c * a.x, c * a.z, c * a.t, c * a.xx - s * a.x * a.x, c * a.zz - s * a.z * a.z};
}
inline Jet cos(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {c, -s * a.x, -s * a.z, -s * a.t, -s * a.xx - c * a.x * a.x, -s * a.zz - c * a.z * a.z};
}

/// Residual of the transport equation for q with velocity (u, w) and diffusivity D:
/// q_t + (q u)_x + (q w)_z - D (q_xx + q_zz), i.e. the source that makes q exact.
inline double transport_source(Jet q, Jet u, Jet w, double diffusivity) {
  const Jet flux_x = q * u;
  const Jet flux_z = q * w;
  return q.t + flux_x.x + flux_z.z - diffusivity * (q.xx + q.zz);
}

}  // namespace polyseg::transport::testing
