# Comau Racer 3 drive data. ASSUMED VALUES: Comau publishes no gear ratios, rotor inertias, friction
# or motor characteristics for this robot (see SOURCES.md). The numbers below are plausible for a
# 3 kg-payload arm with harmonic-drive-class gearing and small AC servo motors; they exist so that
# the planner and the SIL bench have drive dynamics of the right order, not as identified data.
#
# Torque-speed curves (joint side): the peak torque of the paper's Table I holds up to half of the
# URDF velocity limit and falls linearly to half the peak at the URDF velocity limit (the Table I
# velocity limit is 90 % of it, where 60 % of the peak remains). This shape is also an assumption.
#
# What the SIL's realistic plant adds (docs/sil.md), also assumed: a torque loop of 800 Hz bandwidth
# (a current loop of a few kHz, as servo drives have); gear stiffness of the class of Harmonic
# Drive CSF component sets (catalogue K3, the high-torque region) of the size a joint of this torque
# would carry: about 4e4 N m/rad for joints 1-2, 2e4 for joint 3 and 7e3 for the wrist; damping for
# 5 % of critical against the rotor's reflected inertia G² J_m (a gear's hysteresis loss).
robot: racer3
source: assumed, see SOURCES.md
joints:
  joint_1:
    gear_ratio: 100
    rotor_inertia_kg_m2: 3.0e-5
    viscous_friction_N_m_s_per_rad: 2.0e-5
    coulomb_friction_N_m: [0.03, -0.03]
    torque_speed_curve: [[0.0, 328], [3.8395, 328], [7.679, 164]]
    torque_bandwidth_hz: 800
    gear_stiffness_N_m_per_rad: 4.0e+04
    gear_damping_N_m_s_per_rad: 11.0
  joint_2:
    gear_ratio: 100
    rotor_inertia_kg_m2: 3.0e-5
    viscous_friction_N_m_s_per_rad: 2.0e-5
    coulomb_friction_N_m: [0.03, -0.03]
    torque_speed_curve: [[0.0, 320], [3.927, 320], [7.854, 160]]
    torque_bandwidth_hz: 800
    gear_stiffness_N_m_per_rad: 4.0e+04
    gear_damping_N_m_s_per_rad: 11.0
  joint_3:
    gear_ratio: 80
    rotor_inertia_kg_m2: 1.5e-5
    viscous_friction_N_m_s_per_rad: 1.5e-5
    coulomb_friction_N_m: [0.02, -0.02]
    torque_speed_curve: [[0.0, 145], [4.3635, 145], [8.727, 72.5]]
    torque_bandwidth_hz: 800
    gear_stiffness_N_m_per_rad: 2.0e+04
    gear_damping_N_m_s_per_rad: 4.4
  joint_4:
    gear_ratio: 80
    rotor_inertia_kg_m2: 5.0e-6
    viscous_friction_N_m_s_per_rad: 5.0e-6
    coulomb_friction_N_m: [0.01, -0.01]
    torque_speed_curve: [[0.0, 61], [5.236, 61], [10.472, 30.5]]
    torque_bandwidth_hz: 800
    gear_stiffness_N_m_per_rad: 7.0e+03
    gear_damping_N_m_s_per_rad: 1.5
  joint_5:
    gear_ratio: 80
    rotor_inertia_kg_m2: 5.0e-6
    viscous_friction_N_m_s_per_rad: 5.0e-6
    coulomb_friction_N_m: [0.01, -0.01]
    torque_speed_curve: [[0.0, 61], [5.236, 61], [10.472, 30.5]]
    torque_bandwidth_hz: 800
    gear_stiffness_N_m_per_rad: 7.0e+03
    gear_damping_N_m_s_per_rad: 1.5
  joint_6:
    gear_ratio: 50
    rotor_inertia_kg_m2: 3.0e-6
    viscous_friction_N_m_s_per_rad: 4.0e-6
    coulomb_friction_N_m: [0.008, -0.008]
    torque_speed_curve: [[0.0, 40], [7.854, 40], [15.708, 20]]
    torque_bandwidth_hz: 800
    gear_stiffness_N_m_per_rad: 7.0e+03
    gear_damping_N_m_s_per_rad: 0.72
