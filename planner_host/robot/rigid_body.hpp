// Host helpers on rigid-body inertia: moving a body into another frame, lumping two bodies, and
// whether an inertia tensor is one a body can have.
#pragma once

#include <array>
#include <string>

#include "planner_host/robot/robot_description.hpp"

namespace cograsp::robot {

model::BodyInertia<Q> zero_body();

// The body given in frame B, expressed in frame A, where `b_in_a` is B's pose in A.
model::BodyInertia<Q> transform_body(const model::BodyInertia<Q>& body, const model::Pose<Q>& b_in_a);

// One body with the mass, centre of mass and inertia of both (same frame).
model::BodyInertia<Q> combine(const model::BodyInertia<Q>& a, const model::BodyInertia<Q>& b);

// The eigenvalues of a symmetric 3×3 tensor, ascending (closed form, trigonometric).
std::array<double, 3> principal_moments(const num::Mat3<double>& inertia);

// Empty when the tensor is physical: symmetric, finite, its principal moments non-negative and each
// at most the sum of the other two (within `tolerance` of the largest); otherwise why not.
std::string why_not_physical(const num::Mat3<double>& inertia, double tolerance = 1e-9);

}  // namespace cograsp::robot
