// libFuzzer harness of the pbe core on arbitrary bytes: moment inversion (both methods, any n),
// realizability and the DQMOM source solve. Traps (a finding) when a documented invariant
// breaks: an exception other than InputError from check_realizability, a non-finite or
// negative output, unsorted nodes, a node count that does not match the status, non-zero
// sources after invalid input. Build and run: fuzz/run_fuzz.sh SECONDS.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "polyseg/pbe/dqmom.hpp"
#include "polyseg/pbe/errors.hpp"
#include "polyseg/pbe/inversion.hpp"
#include "polyseg/pbe/realizability.hpp"

namespace {

using namespace polyseg::pbe;

void require(bool condition) {
  if (!condition) __builtin_trap();
}

void check_inversion(QuadratureInverter& inverter, const std::vector<double>& moments, int n) {
  inverter.compute(moments, n);
  const int size = inverter.size();
  switch (inverter.info()) {
    case InversionStatus::success:
      require(size == n);
      break;
    case InversionStatus::reduced:
      require(size >= 1 && size < n);
      break;
    default:
      require(size == 0);
      return;
  }
  for (int a = 0; a < size; ++a) {
    require(std::isfinite(inverter.nodes()[a]) && std::isfinite(inverter.weights()[a]));
    require(inverter.weights()[a] >= 0.0);
    if (a > 0) require(inverter.nodes()[a - 1] <= inverter.nodes()[a]);
  }
}

void check_dqmom(const std::vector<double>& values, int n) {
  std::vector<double> phi, xi, chi;
  for (std::size_t i = 0; i + 2 < values.size() && static_cast<int>(phi.size()) < n; i += 3) {
    phi.push_back(values[i]);
    xi.push_back(values[i + 1]);
    chi.push_back(values[i + 2]);
  }
  DqmomSolver solver;
  solver.compute(phi, xi, chi);
  bool finite = !phi.empty();
  for (std::size_t a = 0; a < phi.size(); ++a) {
    finite = finite && std::isfinite(phi[a]) && std::isfinite(xi[a]) && std::isfinite(chi[a]);
  }
  if (!finite) require(solver.info() == DqmomStatus::invalid_input);
  for (int a = 0; a < solver.size(); ++a) {
    require(std::isfinite(solver.c_phi()[a]) && std::isfinite(solver.c_sigma()[a]) &&
            std::isfinite(solver.c_xi()[a]));
    if (solver.info() == DqmomStatus::invalid_input) {
      require(solver.c_phi()[a] == 0.0 && solver.c_sigma()[a] == 0.0);
    }
  }
  require(std::isfinite(solver.condition()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const int n = data[0] % 20;  // 0 .. 19: also outside [1, kMaxNodes]
  const int mode = data[1];
  std::vector<double> values((size - 2) / sizeof(double));
  if (!values.empty()) std::memcpy(values.data(), data + 2, values.size() * sizeof(double));
  if (mode & 1) {  // moments as scaled magnitudes: exercise the extreme dynamic range cheaply
    for (double& v : values) {
      if (std::isfinite(v)) v = std::ldexp(1.0, static_cast<int>(std::fmod(v, 2100.0)));
    }
  }
  static QuadratureInverter wheeler(InversionMethod::wheeler);
  static QuadratureInverter product_difference(InversionMethod::product_difference);
  check_inversion(wheeler, values, n);
  check_inversion(product_difference, values, n);
  if (!values.empty() && values.size() <= static_cast<std::size_t>(kMaxMoments)) {
    try {
      check_realizability(values, mode & 2 ? Support::real_line() : Support::half_line());
    } catch (const InputError&) {
      // documented for NaN/Inf and bad sizes
    }
  }
  check_dqmom(values, n);
  return 0;
}
