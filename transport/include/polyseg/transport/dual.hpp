#pragma once
// Forward-mode dual numbers: a value and its derivatives along N directions, for the exact
// Jacobians of the closures and the transport operator (transport_jacobian.hpp). Fixed size,
// so a Dual lives on the stack and the Jacobian loops allocate nothing.
//
// Only what the closures and kernels use is defined: arithmetic, comparisons on the value,
// abs, log, exp, expm1, sqrt, pow with a constant exponent. At a kink (abs at 0, the branches
// of a comparison) the derivative is that of the branch taken, as in the double code.
#include <array>
#include <cmath>

namespace polyseg::transport {

template <int N>
struct Dual {
  double value = 0.0;
  std::array<double, N> d{};

  Dual() = default;
  Dual(double v) : value(v) {}  // NOLINT: constants mix with duals as in the double code
  /// The independent variable `direction` with value v.
  static Dual variable(double v, int direction) {
    Dual x(v);
    x.d[direction] = 1.0;
    return x;
  }

  Dual& operator+=(const Dual& b) {
    value += b.value;
    for (int i = 0; i < N; ++i) d[i] += b.d[i];
    return *this;
  }
  Dual& operator-=(const Dual& b) {
    value -= b.value;
    for (int i = 0; i < N; ++i) d[i] -= b.d[i];
    return *this;
  }
  Dual& operator*=(const Dual& b) {
    for (int i = 0; i < N; ++i) d[i] = d[i] * b.value + value * b.d[i];
    value *= b.value;
    return *this;
  }
  Dual& operator/=(const Dual& b) {
    const double inverse = 1.0 / b.value;
    value *= inverse;
    for (int i = 0; i < N; ++i) d[i] = (d[i] - value * b.d[i]) * inverse;
    return *this;
  }
};

/// The value of a double or a Dual.
inline double value_of(double x) {
  return x;
}
template <int N>
double value_of(const Dual<N>& x) {
  return x.value;
}

/// x with the derivative vector scaled: f(x) for f' = slope at x.
template <int N>
Dual<N> chain(const Dual<N>& x, double f, double slope) {
  Dual<N> r(f);
  for (int i = 0; i < N; ++i) r.d[i] = slope * x.d[i];
  return r;
}

template <int N>
Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
  return a += b;
}
template <int N>
Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
  return a -= b;
}
template <int N>
Dual<N> operator*(Dual<N> a, const Dual<N>& b) {
  return a *= b;
}
template <int N>
Dual<N> operator/(Dual<N> a, const Dual<N>& b) {
  return a /= b;
}
template <int N>
Dual<N> operator-(Dual<N> a) {
  a.value = -a.value;
  for (int i = 0; i < N; ++i) a.d[i] = -a.d[i];
  return a;
}
template <int N>
Dual<N> operator+(Dual<N> a, double b) {
  a.value += b;
  return a;
}
template <int N>
Dual<N> operator+(double b, Dual<N> a) {
  a.value += b;
  return a;
}
template <int N>
Dual<N> operator-(Dual<N> a, double b) {
  a.value -= b;
  return a;
}
template <int N>
Dual<N> operator-(double b, const Dual<N>& a) {
  return -a + b;
}
template <int N>
Dual<N> operator*(Dual<N> a, double b) {
  a.value *= b;
  for (int i = 0; i < N; ++i) a.d[i] *= b;
  return a;
}
template <int N>
Dual<N> operator*(double b, Dual<N> a) {
  return a * b;
}
template <int N>
Dual<N> operator/(Dual<N> a, double b) {
  return a * (1.0 / b);
}
template <int N>
Dual<N> operator/(double a, const Dual<N>& b) {
  const double r = a / b.value;
  return chain(b, r, -r / b.value);
}

#define POLYSEG_DUAL_COMPARISON(OP)                      \
  template <int N>                                       \
  bool operator OP(const Dual<N>& a, const Dual<N>& b) { \
    return a.value OP b.value;                           \
  }                                                      \
  template <int N>                                       \
  bool operator OP(const Dual<N>& a, double b) {         \
    return a.value OP b;                                 \
  }                                                      \
  template <int N>                                       \
  bool operator OP(double a, const Dual<N>& b) {         \
    return a OP b.value;                                 \
  }
POLYSEG_DUAL_COMPARISON(<)
POLYSEG_DUAL_COMPARISON(>)
POLYSEG_DUAL_COMPARISON(<=)
POLYSEG_DUAL_COMPARISON(>=)
POLYSEG_DUAL_COMPARISON(==)
POLYSEG_DUAL_COMPARISON(!=)
#undef POLYSEG_DUAL_COMPARISON

template <int N>
Dual<N> abs(const Dual<N>& x) {
  return x.value < 0.0 ? -x : x;
}
template <int N>
Dual<N> log(const Dual<N>& x) {
  return chain(x, std::log(x.value), 1.0 / x.value);
}
template <int N>
Dual<N> exp(const Dual<N>& x) {
  const double e = std::exp(x.value);
  return chain(x, e, e);
}
template <int N>
Dual<N> expm1(const Dual<N>& x) {
  return chain(x, std::expm1(x.value), std::exp(x.value));
}
template <int N>
Dual<N> sqrt(const Dual<N>& x) {
  const double r = std::sqrt(x.value);
  return chain(x, r, 0.5 / r);
}
template <int N>
Dual<N> pow(const Dual<N>& x, double p) {
  const double r = std::pow(x.value, p);
  return chain(x, r, p * std::pow(x.value, p - 1.0));
}
template <int N>
const Dual<N>& max(const Dual<N>& a, const Dual<N>& b) {
  return a.value < b.value ? b : a;
}
template <int N>
const Dual<N>& min(const Dual<N>& a, const Dual<N>& b) {
  return b.value < a.value ? b : a;
}

}  // namespace polyseg::transport
