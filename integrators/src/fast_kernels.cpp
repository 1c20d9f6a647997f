#include "fast_kernels.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace polyseg::integrators::detail {

namespace {

sunindextype length(N_Vector v) {
  return NV_LENGTH_S(v);
}
double* data(N_Vector v) {
  return NV_DATA_S(v);
}

/// z = a x + b y, rounded as SUNDIALS's N_VLinearSum_Serial: a (x + y) when a = b and a (x - y)
/// when a = -b (its VScaleSum, VScaleDiff), so that results stay those of the library.
void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  const sunindextype n = length(z);
  const bool units = (a == 1.0 || a == -1.0) && (b == 1.0 || b == -1.0);
  if (!units && a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (!units && a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}
void constant(double c, N_Vector z) {
  std::fill_n(data(z), length(z), c);
}
void product(N_Vector x, N_Vector y, N_Vector z) {
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = xd[i] * yd[i];
}
void divide(N_Vector x, N_Vector y, N_Vector z) {
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = xd[i] / yd[i];
}
void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = c * xd[i];
}
void absolute(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = std::abs(xd[i]);
}
void inverse(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = 1.0 / xd[i];
}
void add_constant(N_Vector x, double b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = xd[i] + b;
}
double dot(N_Vector x, N_Vector y) {
  const double* xd = data(x);
  const double* yd = data(y);
  double sum = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}
double max_norm(N_Vector x) {
  const double* xd = data(x);
  double largest = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) largest = std::max(largest, std::abs(xd[i]));
  return largest;
}
double weighted_square_sum(N_Vector x, N_Vector w) {
  const double* xd = data(x);
  const double* wd = data(w);
  double sum = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}
double weighted_rms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(length(x)));
}
double minimum(N_Vector x) {
  const double* xd = data(x);
  double smallest = xd[0];
  for (sunindextype i = 1, n = length(x); i < n; ++i) smallest = std::min(smallest, xd[i]);
  return smallest;
}
/// z = sum_k c_k X_k (z may be X_0).
int linear_combination(int count, double* c, N_Vector* X, N_Vector z) {
  double* zd = data(z);
  const sunindextype n = length(z);
  if (count == 1) {
    scale(c[0], X[0], z);
    return 0;
  }
  const double* x0 = data(X[0]);
  const double* x1 = data(X[1]);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c[0] * x0[i] + c[1] * x1[i];
  for (int k = 2; k < count; ++k) {
    const double* xk = data(X[k]);
    const double ck = c[k];
    for (sunindextype i = 0; i < n; ++i) zd[i] += ck * xk[i];
  }
  return 0;
}
/// Z_k = a_k x + Y_k.
int scale_add_multi(int count, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const double* xd = data(x);
  const sunindextype n = length(x);
  for (int k = 0; k < count; ++k) {
    const double* yd = data(Y[k]);
    double* zd = data(Z[k]);
    const double ak = a[k];
    for (sunindextype i = 0; i < n; ++i) zd[i] = ak * xd[i] + yd[i];
  }
  return 0;
}
int dot_multi(int count, N_Vector x, N_Vector* Y, double* d) {
  for (int k = 0; k < count; ++k) d[k] = dot(x, Y[k]);
  return 0;
}

/// The whole storage of a band matrix (column-major, ldim rows per column).
sunindextype band_storage(SUNMatrix m) {
  return SM_COLUMNS_B(m) * SM_LDIM_B(m);
}

int band_zero(SUNMatrix m) {
  std::memset(SM_DATA_B(m), 0, sizeof(double) * static_cast<std::size_t>(band_storage(m)));
  return 0;
}
int band_copy(SUNMatrix from, SUNMatrix to) {
  // Same shape: ARKODE copies the saved Jacobian into the Newton matrix it was cloned from.
  if (SM_LDIM_B(from) != SM_LDIM_B(to) || SM_COLUMNS_B(from) != SM_COLUMNS_B(to) ||
      SM_UBAND_B(from) != SM_UBAND_B(to) || SM_LBAND_B(from) != SM_LBAND_B(to))
    return SUNMAT_ILL_INPUT;
  std::memcpy(SM_DATA_B(to), SM_DATA_B(from),
              sizeof(double) * static_cast<std::size_t>(band_storage(from)));
  return 0;
}
/// A = c A + I.
int band_scale_add_identity(double c, SUNMatrix m) {
  double* d = SM_DATA_B(m);
  for (sunindextype i = 0, n = band_storage(m); i < n; ++i) d[i] *= c;
  for (sunindextype j = 0, n = SM_COLUMNS_B(m); j < n; ++j) SM_ELEMENT_B(m, j, j) += 1.0;
  return 0;
}

/// The library's clone takes the library's ops (SUNBandMatrixStorage): the saved Jacobian
/// the linear-solver interfaces clone from the Newton matrix, whose copy into the Newton
/// matrix runs every setup, then missed the compiled kernels.
SUNMatrix band_clone(SUNMatrix m) {
  SUNMatrix copy = SUNBandMatrixStorage(SM_COLUMNS_B(m), SM_UBAND_B(m), SM_LBAND_B(m),
                                        SM_SUBAND_B(m), m->sunctx);
  if (copy != nullptr) install_fast_band_ops(copy);
  return copy;
}

}  // namespace

void install_fast_vector_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = divide;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot;
  ops->nvmaxnorm = max_norm;
  ops->nvwrmsnorm = weighted_rms_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvmin = minimum;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvdotprodmulti = dot_multi;
}

void install_fast_band_ops(SUNMatrix m) {
  m->ops->clone = band_clone;
  m->ops->zero = band_zero;
  m->ops->copy = band_copy;
  m->ops->scaleaddi = band_scale_add_identity;
}

}  // namespace polyseg::integrators::detail
