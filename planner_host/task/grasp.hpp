// Grasp kinetostatics of section IV (eqs. 11–22): the grasp matrix W, its G-weighted pseudoinverse
// W#, the orthogonal complement V and V#, the object's Newton–Euler equations along the path (18)
// and the end-effector wrenches that move the object (19)–(20) and prestress it (21)–(22).
// Wrenches are (force; moment), world-expressed; h_Ei is what end effector i exerts on the object.
#pragma once

#include <Eigen/Dense>
#include <array>

#include "planner_host/path/object_path.hpp"

namespace cograsp::task {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec3e = Eigen::Vector3d;

Eigen::Matrix3d skew(const Vec3e& r);

// (11) h_S = W h_E12 with W = [I 0 I 0; r̃1 I r̃2 I].
Eigen::Matrix<double, 6, 12> grasp_matrix(const Vec3e& r_SE1, const Vec3e& r_SE2);
// (13) W# = G Wᵀ (W G Wᵀ)⁻¹ in closed form, the equal distribution.
Eigen::Matrix<double, 12, 6> grasp_pseudoinverse(const Vec3e& r_SE1, const Vec3e& r_SE2);
// The G of (13), for checking the closed form against the definition.
Eigen::Matrix<double, 12, 12> grasp_weighting();
// (14) V with W V = 0, and V#.
Eigen::Matrix<double, 12, 6> grasp_null_space(const Vec3e& r_SE1, const Vec3e& r_SE2);
Eigen::Matrix<double, 6, 12> grasp_null_space_pseudoinverse(const Vec3e& r_SE1, const Vec3e& r_SE2);

// (18) ½ a_S z' + b_S z + c_S = h_S, the wrench the end effectors must apply together.
struct ObjectWrenchCoefficients {
  Vec6 a_half;  // ½ a_S: multiplies z'
  Vec6 b;       // multiplies z
  Vec6 c;       // constant: gravity
};
ObjectWrenchCoefficients object_wrench(const path::ObjectKinematics& k, double mass_kg,
                                       const Eigen::Matrix3d& inertia_body, const Vec3e& gravity);

// (19)–(20): h_SEi = (½ f_S, ½ (m_S − r̃_SEi f_S)).
std::array<Vec6, 2> distribute(const Vec6& h_S, const Vec3e& r_SE1, const Vec3e& r_SE2);
// (21): the prestress (f_I, m_I) as end-effector wrenches that add up to no net wrench.
std::array<Vec6, 2> internal_wrenches(const Vec3e& f_I, const Vec3e& m_I, const Vec3e& r_SE1, const Vec3e& r_SE2);

}  // namespace cograsp::task
