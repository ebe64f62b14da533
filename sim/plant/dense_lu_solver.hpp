// CVODE's dense direct linear solver for the Newton matrix I − γJ, on DenseLu: the same algorithm
// as SUNDIALS' SUNLinSol_Dense (LU with partial pivoting, then two triangular solves) behind the same
// SUNLinearSolver interface, for a size fixed at compile time (docs/sil.md: what SUNDIALS' own cost).
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace cograsp::sim {

// A solver for N×N dense SUNMatrix systems; free it with SUNLinSolFree.
template <int N>
SUNLinearSolver make_dense_lu_solver(SUNContext context);

}  // namespace cograsp::sim
