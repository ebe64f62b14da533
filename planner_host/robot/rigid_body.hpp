// Host helpers on rigid-body inertia: moving a body into another frame and lumping two bodies.
#pragma once

#include "planner_host/robot/robot_description.hpp"

namespace cograsp::robot {

model::BodyInertia<Q> zero_body();

// The body given in frame B, expressed in frame A, where `b_in_a` is B's pose in A.
model::BodyInertia<Q> transform_body(const model::BodyInertia<Q>& body, const model::Pose<Q>& b_in_a);

// One body with the mass, centre of mass and inertia of both (same frame).
model::BodyInertia<Q> combine(const model::BodyInertia<Q>& a, const model::BodyInertia<Q>& b);

}  // namespace cograsp::robot
