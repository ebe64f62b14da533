// The controller's robot model: the generic kinematics and dynamics for a 6-joint chain in the
// fixed-point formats of FixedQuantities, compiled once (fixed_model.cpp) so that every user links
// the same code and the firmware symbol checks see it.
#pragma once

#include "firmware/model/fixed_quantities.hpp"
#include "firmware/model/jacobian.hpp"
#include "firmware/model/mass_matrix.hpp"
#include "firmware/model/rnea.hpp"
#include "firmware/model/task_space.hpp"

namespace cograsp::model {

using FixedChain6 = Chain<FixedQuantities, 6>;
using FixedKinematics6 = ChainKinematics<FixedQuantities, 6>;
using FixedJacobian6 = Jacobian<FixedQuantities, 6>;
// J and J^-1 as plain matrices: ±1024 with 4.8e-7 resolution holds the m/rad and rad/rad entries
// of J and those of J^-1 up to 1024 rad/m, which the Racer 3 reaches only next to a singularity
// (entries above 160 occur with the smallest pivot still at 0.057).
using JacobianEntry = num::Fixed<21>;
using JacobianMatrix = num::Matrix<JacobianEntry, 6, 6>;
// diag Λ (eq. 38): kg for the linear rows (±32768: Λ grows without bound towards a singularity),
// kg m² for the angular rows (±128); the intermediates M x_k in kg m (±32768) and kg m² (±2048).
using TaskMassLinear = num::Fixed<16>;
using TaskMassAngular = num::Fixed<24>;
using TaskMomentLinear = num::Fixed<16>;
using TaskMomentAngular = num::Fixed<20>;
using FixedTaskMass = TaskSpaceMassDiagonal<TaskMassLinear, TaskMassAngular>;

extern template void forward_kinematics<FixedQuantities, 6>(const FixedChain6&,
                                                            const JointVector<FixedQuantities::Angle, 6>&,
                                                            FixedKinematics6&);
extern template void jacobian<FixedQuantities, 6>(const FixedChain6&, const FixedKinematics6&, FixedJacobian6&);
extern template ToolAcceleration<FixedQuantities> jdot_qdot<FixedQuantities, 6>(
    const FixedChain6&, const FixedKinematics6&, const JointVector<FixedQuantities::AngularVelocity, 6>&);
extern template void rnea<FixedQuantities, 6>(const FixedChain6&, const Array<Pose<FixedQuantities>, 6>&,
                                              const RneaInput<FixedQuantities, 6>&,
                                              JointVector<FixedQuantities::Torque, 6>&);
extern template void mass_matrix<FixedQuantities, 6>(const FixedChain6&, const Array<Pose<FixedQuantities>, 6>&,
                                                     JointMatrix<FixedQuantities::Inertia, 6>&);
extern template JacobianEntry inverse_jacobian<JacobianEntry>(const JacobianMatrix&, JacobianMatrix&);
extern template FixedTaskMass
task_space_mass_diagonal<TaskMomentLinear, TaskMomentAngular, TaskMassLinear, TaskMassAngular>(
    const JacobianMatrix&, const JointMatrix<FixedQuantities::Inertia, 6>&);

}  // namespace cograsp::model
