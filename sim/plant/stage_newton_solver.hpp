// Newton's method for ARKODE's implicit stages, G(z_cor) = z_cor − γ f_I(z_pred + z_cor) − s = 0, that
// starts with the rows f_I leaves zero already solved. Those rows (the positions) are a stage's
// quadrature alone, z_cor,i = s_i, so the first residual is evaluated at the stage's own joint angles,
// and every iteration of a stage sees one q (the plant's kinematics and M(q) are then made once per
// stage, where SUNDIALS' Newton, starting at the predictor, makes them twice).
//
// Otherwise it is the modified Newton iteration of SUNDIALS' own solver: the residual, a linear
// solve and ARKODE's convergence test per iteration, and after a recoverable failure one retry from
// the same start with the Newton matrix set up anew.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <vector>

namespace cograsp::sim {

// For ARKStep on vectors like `like`: rows i with zero_rows[i] true must have f_I,i ≡ 0. Free the
// solver with SUNNonlinSolFree.
SUNNonlinearSolver make_stage_newton_solver(SUNContext context, N_Vector like, const std::vector<bool>& zero_rows);

}  // namespace cograsp::sim
