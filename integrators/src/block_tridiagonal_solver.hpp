#pragma once
// Block-tridiagonal direct linear solver for ARKODE's Newton systems (private to integrators/).
//
// Contract: the system matrix arrives as a SUNDIALS band matrix (ARKODE forms I - gamma J in
// it from the difference-quotient band Jacobian). The solver reads only its block-tridiagonal
// part: blocks of `block_size` unknowns coupled to the neighbouring blocks (a 1D grid with
// `block_size` unknowns per cell). Entries of the band outside those blocks are ignored, which
// gives an approximate Newton matrix when the true coupling is wider (more Newton iterations,
// same converged answer). Setup factorises by block LU without pivoting between blocks (partial
// pivoting inside each diagonal block): the block Thomas algorithm. A solve costs 3 b^2
// multiply-adds per block, against about 2 (2b-1) b for SUNDIALS' banded LU with its pivoting
// fill-in band (and the band solver's column-oriented loops run slower). A singular diagonal
// block is a recoverable setup failure (ARKODE retries a smaller step). Setup and solve
// allocate nothing.
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace polyseg::integrators::detail {

/// Creates the solver for `size` unknowns in blocks of `block_size` (size % block_size == 0,
/// the band of the matrix at least 2 block_size - 1 on each side). nullptr on failure.
SUNLinearSolver make_block_tridiagonal_solver(long size, int block_size, SUNContext context);

}  // namespace polyseg::integrators::detail
