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
// J and J^-1 as plain matrices: ±128 with 6e-8 resolution holds m/rad and rad/rad entries and the
// inverse away from singularities (the smallest pivot says how far).
using JacobianEntry = num::Fixed<24>;
using JacobianMatrix = num::Matrix<JacobianEntry, 6, 6>;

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

}  // namespace cograsp::model
