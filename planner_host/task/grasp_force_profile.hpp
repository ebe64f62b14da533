// The grasp-force profile of a plan (issue 20, the paper's future work "the determination of the
// virtual penetration for a given motion"): the internal force f_I*(t) that keeps the band (27) and
// the friction cone (28) of both contacts with the largest margin, and the virtual penetration
// Δx_i(t) whose closed-loop normal force, through the admittance (6) along the normal and the pad's
// compliance, is f_N,i*(t) = f_I*(t) + (the plan's f_N,i − f_I0).
//
// The plan was made with a constant f_I0 (the scenario's grasp force); its f_N,i − f_I0 is the share
// of the object's motion and its f_T,i does not depend on f_I (f_I acts along the normals). So both
// margins are linear in f_I at every sample, and so is the choice: the centre of the tube of f_I
// that every bound leaves, smoothed, and blended with f_I0 so that the worst margin over the motion
// is never smaller than the constant force's.
#pragma once

#include <array>
#include <vector>

#include "planner_host/scenario/scenario.hpp"

namespace cograsp::task {

// What the profile depends on, from the scenario: the plan's constant internal force, the band and
// the planner's μ, the admittance along the normal (k₁, ξ₁, k_M: m₁ = k_M Λ_E,11, d₁ = 2ξ₁√(k₁m₁)) and
// the pad's compliance (the sil block's contact stiffness and damping).
struct GraspForceModel {
  double internal_force_N = 0;  // f_I0, the plan's
  double normal_force_min_N = 0, normal_force_max_N = 0;
  double friction_coefficient = 0;
  double stiffness_N_m = 0, damping_ratio = 0, k_M = 1;
  double contact_stiffness_N_m = 0, contact_damping_N_s_m = 0;
  double smoothing_s = 0.01;  // the Gaussian's standard deviation the tube's centre is smoothed with
};
GraspForceModel grasp_force_model(const scenario::Scenario& scenario, const scenario::AdmittanceSettings& admittance);

// One contact along the plan, one value per controller sample.
struct ContactSeries {
  std::vector<double> normal_N;      // the plan's f_N (made with f_I0)
  std::vector<double> tangential_N;  // the plan's |f_T|
  std::vector<double> task_mass_kg;  // Λ_E,11 at q_d: the admittance's mass along the normal over k_M
};

struct ForceMargins {
  double band_N = 0;  // worst over the samples and both contacts of min(f_N − f_min, f_max − f_N)
  double cone_N = 0;  // worst of f_N − |f_T| / μ: how much f_N may lose before the contact slides
  double worst_N() const { return band_N < cone_N ? band_N : cone_N; }
};

struct GraspForceProfile {
  std::vector<double> internal_N;                    // f_I*(t)
  std::array<std::vector<double>, 2> normal_N;       // f_N,i*(t)
  std::array<std::vector<double>, 2> penetration_m;  // Δx_i(t), along the normal into the object
  ForceMargins margins;                              // of f_N*
  ForceMargins constant_margins;                     // of the plan's f_N (constant f_I0)
  double blend = 0;                                  // the share of the smoothed centre taken
};

// Throws std::invalid_argument when the series are empty or of different lengths.
GraspForceProfile grasp_force_profile(const GraspForceModel& model, double period_s,
                                      const std::array<ContactSeries, 2>& contacts);

}  // namespace cograsp::task
