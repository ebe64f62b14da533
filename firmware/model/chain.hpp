// Parameters of a serial chain of N revolute joints: what the generic kinematics and dynamics need,
// nothing more. Fixed size, no heap: the same struct lives in the controller image.
//
// Frames: frame 0 is the chain's base. Frame i (i = 1..N) is attached to link i and turns with joint i;
// at q_i = 0 it sits at `origin` with `rotation` relative to frame i-1 (URDF joint origin semantics).
// The tool frame is fixed in frame N.
#pragma once

#include <array>

#include "firmware/model/joint_axis.hpp"
#include "firmware/num/mat3.hpp"

namespace cograsp::model {

// A fixed-size array indexed by joint. The size is an expression so that N is always deduced from the
// Chain argument (std::array's size_t parameter would not deduce an int N).
template <class T, int N>
using Array = std::array<T, static_cast<std::size_t>(N)>;

template <class Q>
struct Pose {
  num::Mat3<typename Q::Real> rotation;  // columns: the frame's axes in the reference frame
  num::Vec3<typename Q::Length> origin;  // the frame's origin in the reference frame
};

template <class Q>
struct JointGeometry {
  num::Mat3<typename Q::Real> rotation;  // frame i relative to frame i-1 at q_i = 0
  num::Vec3<typename Q::Length> origin;  // origin of frame i in frame i-1
  num::Vec3<typename Q::Real> axis;      // unit rotation axis in frame i
  // axis = ±e_k: principal_axis(axis), set by the chain's builder; the default (k = -1) takes the
  // general formulas, right for any axis.
  PrincipalAxis principal{-1, 1};
};

template <class Q>
struct BodyInertia {
  typename Q::Mass mass;
  num::Vec3<typename Q::Length> com;           // centre of mass in the link frame
  num::Mat3<typename Q::Inertia> inertia_com;  // about the centre of mass, link-frame axes
};

// Drive parameters referred to the joint side: rotor inertia J_m G^2, viscous friction B G^2,
// Coulomb friction T_c |G| (positive for q' > 0, negative for q' < 0).
template <class Q>
struct DriveParams {
  typename Q::Ratio gear_ratio;
  typename Q::Inertia rotor_inertia;
  typename Q::Damping viscous;
  typename Q::Torque coulomb_positive;
  typename Q::Torque coulomb_negative;
};

template <class Q, int N>
struct Chain {
  static_assert(N >= 1, "a chain has at least one joint");
  static constexpr int dof = N;
  Array<JointGeometry<Q>, N> joints;
  Array<BodyInertia<Q>, N> bodies;
  Array<DriveParams<Q>, N> drives;
  Pose<Q> tool;  // tool frame in frame N
};

template <class T, int N>
using JointVector = Array<T, N>;

// A wrench the tool exerts on its environment, in tool-frame coordinates, moment about the tool origin.
template <class Q>
struct ToolWrench {
  num::Vec3<typename Q::Force> force;
  num::Vec3<typename Q::Torque> moment;
};

}  // namespace cograsp::model
