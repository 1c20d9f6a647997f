#pragma once
// Compiled replacements for the serial N_Vector and band SUNMatrix kernels ARKODE calls
// (private).
//
// Why: Debian's SUNDIALS 6.4.1 (libsundials-arkode5 6.4.1+dfsg1-3) ships these kernels
// unoptimised (each loop keeps its index and sum on the stack: objdump of
// N_VWSqrSumLocal_Serial), and they took 30 % of the default chute scene's time
// (docs/study.md, "Profile"). The ops tables of a vector and a matrix are per object and
// clones copy them, so installing these on the state vector before ARKStepCreate reaches every
// vector ARKODE clones from it. Same operations, same results up to the order of a sum.
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

namespace polyseg::integrators::detail {

/// Replaces the element-wise, reduction and fused ops of serial vector v (and its clones).
void install_fast_vector_ops(N_Vector v);
/// Replaces clone, zero, copy and scaleaddi of band matrix m (clones get them too).
void install_fast_band_ops(SUNMatrix m);

}  // namespace polyseg::integrators::detail
