// A direct linear solver for the plant's Newton matrices A = I − γJ. Rows of J that are all zero
// (the plant's implicit part f_I has no position rows, nor object rows while the object is
// supported) make rows of A the identity's, x_i = b_i. Of the other rows S, those that couple to one
// other unknown only (the rotors: B θ'' sees θ' and q') are eliminated ahead of a dense LU with
// partial pivoting of the rest's Schur complement: for the plant 24 of 67 rows while carrying.
//
// The solver is handed J whenever it changes and γ before every setup, and does not read the
// SUNMatrix ARKODE passes: the rows are sorted once per J, the factorisation made once per setup.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace cograsp::sim {

// A solver for n×n systems; free it with SUNLinSolFree.
SUNLinearSolver make_reduced_newton_solver(SUNContext context, int n);
// J column-major, n², copied.
void set_newton_jacobian(SUNLinearSolver solver, const double* J);
void set_newton_gamma(SUNLinearSolver solver, double gamma);

}  // namespace cograsp::sim
