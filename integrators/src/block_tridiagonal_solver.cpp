#include "block_tridiagonal_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace polyseg::integrators::detail {

namespace {

/// y = m x (y -= m x with Subtract) for a b x b row-major block; B > 0 fixes b at compile time so
/// the loops unroll and vectorise, B = 0 reads it at run time.
template <int B, bool Subtract>
inline void multiply(const double* m, const double* x, double* y, int b) {
  const int n = B > 0 ? B : b;
  for (int r = 0; r < n; ++r) {
    double sum = 0.0;
    for (int c = 0; c < n; ++c) sum += m[r * n + c] * x[c];
    if constexpr (Subtract) {
      y[r] -= sum;
    } else {
      y[r] = sum;
    }
  }
}

/// Calls body(std::integral_constant<int, B>) with B = b for the block sizes of 1D grids with
/// 1..4 nodes and a momentum unknown (stride 2n + 1), so that their loops unroll; B = 0 (run
/// time size) otherwise.
template <class Body>
auto with_block_size(int b, Body body) {
  switch (b) {
    case 3:
      return body(std::integral_constant<int, 3>{});
    case 5:
      return body(std::integral_constant<int, 5>{});
    case 7:
      return body(std::integral_constant<int, 7>{});
    case 9:
      return body(std::integral_constant<int, 9>{});
    default:
      return body(std::integral_constant<int, 0>{});
  }
}

/// Factors of the block Thomas algorithm, row-major b x b blocks per block row i, with
/// D'_i = D_i - A_i G_{i-1} the reduced diagonal block (A_i couples block i to block i-1,
/// C_i block i to block i+1):
///  inverse[i]: D'_i^{-1};  lower[i]: A_i, copied out of the band;  gain[i]: G_i = D'_i^{-1} C_i.
/// Setup: the LU of D'_i (b^3 / 3), then G_i and D'_i^{-1} by substitution and A_i G_{i-1}
/// (3 b^3 multiply-adds a block). The solve is then three block products a block row: a BDF
/// solves ~5x more often than it sets up, and the products' independent rows ran twice as fast
/// as the substitutions' dependent chains.
struct BlockTridiagonal {
  long blocks = 0;
  int b = 0;
  std::vector<double> inverse, lower, gain;
  std::vector<double> reduced, identity;  // one block each: D'_i (factorised), I
  std::vector<int> pivots;                // of the factorised D'_i
  std::vector<double> work;               // one block row of the solve

  double* block(std::vector<double>& v, long i) { return v.data() + i * b * b; }

  /// In-place LU with partial pivoting (whole-row swaps) of the n x n block m; false if
  /// singular. The diagonal keeps the reciprocals of U's pivots: the solves multiply by them
  /// (a division per unknown and Newton iteration was a third of the solve's time).
  template <int B>
  bool factor(double* m, int* pivot) const {
    const int n = B > 0 ? B : b;
    for (int k = 0; k < n; ++k) {
      int p = k;
      for (int r = k + 1; r < n; ++r)
        if (std::abs(m[r * n + k]) > std::abs(m[p * n + k])) p = r;
      pivot[k] = p;
      if (!(std::abs(m[p * n + k]) > 0.0)) return false;
      if (p != k)
        for (int c = 0; c < n; ++c) std::swap(m[k * n + c], m[p * n + c]);
      const double inverse_pivot = 1.0 / m[k * n + k];
      for (int r = k + 1; r < n; ++r) {
        const double factor_rk = m[r * n + k] * inverse_pivot;
        m[r * n + k] = factor_rk;
        for (int c = k + 1; c < n; ++c) m[r * n + c] -= factor_rk * m[k * n + c];
      }
      m[k * n + k] = inverse_pivot;
    }
    return true;
  }

  /// x <- (PLU)^{-1} x for `columns` right-hand sides stored as the rows of x (row-major
  /// n x columns): the updates run along the contiguous rows.
  template <int B, int Columns>
  void lu_solve(const double* m, const int* pivot, double* x) const {
    const int n = B > 0 ? B : b;
    const int w = Columns > 0 ? Columns : n;
    for (int k = 0; k < n; ++k)
      if (pivot[k] != k)
        for (int c = 0; c < w; ++c) std::swap(x[k * w + c], x[pivot[k] * w + c]);
    for (int k = 0; k < n; ++k)
      for (int r = k + 1; r < n; ++r) {
        const double l = m[r * n + k];
        for (int c = 0; c < w; ++c) x[r * w + c] -= l * x[k * w + c];
      }
    for (int k = n - 1; k >= 0; --k) {
      for (int j = k + 1; j < n; ++j) {
        const double u = m[k * n + j];
        for (int c = 0; c < w; ++c) x[k * w + c] -= u * x[j * w + c];
      }
      const double inverse_pivot = m[k * n + k];
      for (int c = 0; c < w; ++c) x[k * w + c] *= inverse_pivot;
    }
  }

  /// Copies the n x n block of band matrix `a` at block row i, block column i + offset.
  template <int B>
  void read_block(double* const* columns, long stored_upper, long i, int offset,
                  double* out) const {
    const int n = B > 0 ? B : b;
    const long first_row = i * n;
    const long first_col = (i + offset) * n;
    for (int c = 0; c < n; ++c) {
      // Band storage: A(row, col) = columns[col][row - col + stored_upper].
      const double* column = columns[first_col + c] + stored_upper - (first_col + c);
      for (int r = 0; r < n; ++r) out[r * n + c] = column[first_row + r];
    }
  }

  template <int B>
  int setup_fixed(SUNMatrix a) {
    const int n = B > 0 ? B : b;
    double* const* columns = SUNBandMatrix_Cols(a);
    const long stored_upper = SUNBandMatrix_StoredUpperBandwidth(a);
    double* d = reduced.data();
    for (long i = 0; i < blocks; ++i) {
      read_block<B>(columns, stored_upper, i, 0, d);
      if (i > 0) {
        const double* g = block(gain, i - 1);
        double* coupling_block = block(lower, i);
        read_block<B>(columns, stored_upper, i, -1, coupling_block);
        for (int r = 0; r < n; ++r)
          for (int k = 0; k < n; ++k) {
            const double ark = coupling_block[r * n + k];
            for (int c = 0; c < n; ++c) d[r * n + c] -= ark * g[k * n + c];
          }
      }
      if (!factor<B>(d, pivots.data())) return SUNLS_LUFACT_FAIL;
      double* inv = block(inverse, i);
      std::copy(identity.begin(), identity.end(), inv);
      lu_solve<B, B>(d, pivots.data(), inv);
      if (i + 1 < blocks) {
        double* g = block(gain, i);
        read_block<B>(columns, stored_upper, i, 1, g);
        lu_solve<B, B>(d, pivots.data(), g);
      }
    }
    return SUNLS_SUCCESS;
  }

  int setup(SUNMatrix a) {
    return with_block_size(b, [&](auto size) { return setup_fixed<decltype(size)::value>(a); });
  }

  template <int B>
  void solve_fixed(double* x) {
    const int n = B > 0 ? B : b;
    double* t = work.data();
    for (long i = 0; i < blocks; ++i) {
      double* xi = x + i * n;
      if (i > 0) multiply<B, true>(block(lower, i), xi - n, xi, n);
      for (int r = 0; r < n; ++r) t[r] = xi[r];
      multiply<B, false>(block(inverse, i), t, xi, n);
    }
    for (long i = blocks - 2; i >= 0; --i) {
      double* xi = x + i * n;
      multiply<B, true>(block(gain, i), xi + n, xi, n);
    }
  }

  void solve(double* x) {
    with_block_size(b, [&](auto size) { solve_fixed<decltype(size)::value>(x); });
  }
};

BlockTridiagonal* content(SUNLinearSolver s) {
  return static_cast<BlockTridiagonal*>(s->content);
}

SUNLinearSolver_Type get_type(SUNLinearSolver) {
  return SUNLINEARSOLVER_DIRECT;
}
SUNLinearSolver_ID get_id(SUNLinearSolver) {
  return SUNLINEARSOLVER_CUSTOM;
}
int initialize(SUNLinearSolver) {
  return SUNLS_SUCCESS;
}
int setup(SUNLinearSolver s, SUNMatrix a) {
  return content(s)->setup(a);
}

int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, double) {
  N_VScale(1.0, b, x);
  content(s)->solve(N_VGetArrayPointer(x));
  return SUNLS_SUCCESS;
}

int free_solver(SUNLinearSolver s) {
  if (s == nullptr) return SUNLS_SUCCESS;
  delete content(s);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_block_tridiagonal_solver(long size, int block_size, SUNContext context) {
  if (block_size < 1 || size % block_size != 0) return nullptr;
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (s == nullptr) return nullptr;
  auto* data = new (std::nothrow) BlockTridiagonal;
  if (data == nullptr) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  data->blocks = size / block_size;
  data->b = block_size;
  const auto entries = static_cast<std::size_t>(size) * block_size;
  data->inverse.resize(entries);
  data->lower.resize(entries);
  data->gain.resize(entries);
  const auto block_entries = static_cast<std::size_t>(block_size) * block_size;
  data->reduced.resize(block_entries);
  data->identity.assign(block_entries, 0.0);
  for (int k = 0; k < block_size; ++k)
    data->identity[static_cast<std::size_t>(k) * (block_size + 1)] = 1.0;
  data->pivots.resize(static_cast<std::size_t>(block_size));
  data->work.resize(static_cast<std::size_t>(block_size));
  s->content = data;
  s->ops->gettype = get_type;
  s->ops->getid = get_id;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->free = free_solver;
  return s;
}

}  // namespace polyseg::integrators::detail
