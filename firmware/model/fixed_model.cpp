#include "firmware/model/fixed_model.hpp"

namespace cograsp::model {

template void forward_kinematics<FixedQuantities, 6>(const FixedChain6&, const JointVector<FixedQuantities::Angle, 6>&,
                                                     FixedKinematics6&);
template void jacobian<FixedQuantities, 6>(const FixedChain6&, const FixedKinematics6&, FixedJacobian6&);
template ToolAcceleration<FixedQuantities> jdot_qdot<FixedQuantities, 6>(
    const FixedChain6&, const FixedKinematics6&, const JointVector<FixedQuantities::AngularVelocity, 6>&);
template void rnea<FixedQuantities, 6>(const FixedChain6&, const Array<Pose<FixedQuantities>, 6>&,
                                       const RneaInput<FixedQuantities, 6>&, JointVector<FixedQuantities::Torque, 6>&);
template void mass_matrix<FixedQuantities, 6>(const FixedChain6&, const Array<Pose<FixedQuantities>, 6>&,
                                              JointMatrix<FixedQuantities::Inertia, 6>&);
template JacobianEntry inverse_jacobian<JacobianEntry>(const JacobianMatrix&, JacobianMatrix&);
template FixedTaskMass task_space_mass_diagonal<TaskMomentLinear, TaskMomentAngular, TaskMassLinear, TaskMassAngular>(
    const JacobianMatrix&, const JointMatrix<FixedQuantities::Inertia, 6>&);

}  // namespace cograsp::model
