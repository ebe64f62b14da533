// A direct linear solver for Newton matrices A = I − γJ whose J has rows that are all zero (the
// plant's implicit part f_I has no position rows, nor object rows while the object is supported):
// such a row of A is the identity's, x_i = b_i, and only the rows S where J is nonzero need a
// factorisation, (A_SS) x_S = b_S − A_{S,S̄} b_S̄. For the plant that is 24 of 43 or 36 of 67 rows:
// a seventh of the dense factorisation's work. Partial pivoting within A_SS.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace cograsp::sim {

// A solver for n×n dense SUNMatrix systems (column-major); free it with SUNLinSolFree.
SUNLinearSolver make_reduced_newton_solver(SUNContext context, int n);

}  // namespace cograsp::sim
