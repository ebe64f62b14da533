// The admittance's task inertia along the plan: M_E = k_M diag Λ_E (38), with Λ_E the task inertia
// in the contact frame. The table carries 1/√diag Λ_E, the grasp-force profile needs the normal's.
#pragma once

#include <array>

#include "firmware/model/chain.hpp"
#include "firmware/model/quantities.hpp"

namespace cograsp::task {

// 1/√diag Λ_E at q, Λ_E the task inertia in the contact frame (eq. 5 with J_E = diag(Rᵀ, Rᵀ) J, so
// J_E⁻¹ = J⁻¹ diag(R, R)): rows 1-3 linear (kg^-1/2), 4-6 angular ((kg m²)^-1/2).
std::array<double, 6> inverse_root_task_inertia(const model::Chain<model::DoubleQuantities, 6>& chain,
                                                const std::array<double, 6>& q);

}  // namespace cograsp::task
