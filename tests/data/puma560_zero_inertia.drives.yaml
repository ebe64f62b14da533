# A drive file with a non-positive rotor inertia on joint 3 (for the CLI error test).
robot: puma560
joints:
  joint_1: {gear_ratio: -62.6111, rotor_inertia_kg_m2: 200.0e-6, viscous_friction_N_m_s_per_rad: 1.48e-3, coulomb_friction_N_m: [0.395, -0.435]}
  joint_2: {gear_ratio: 107.815, rotor_inertia_kg_m2: 200.0e-6, viscous_friction_N_m_s_per_rad: 0.817e-3, coulomb_friction_N_m: [0.126, -0.071]}
  joint_3: {gear_ratio: -53.7063, rotor_inertia_kg_m2: 0, viscous_friction_N_m_s_per_rad: 1.38e-3, coulomb_friction_N_m: [0.132, -0.105]}
  joint_4: {gear_ratio: 76.0364, rotor_inertia_kg_m2: 33.0e-6, viscous_friction_N_m_s_per_rad: 71.2e-6, coulomb_friction_N_m: [11.2e-3, -16.9e-3]}
  joint_5: {gear_ratio: 71.923, rotor_inertia_kg_m2: 33.0e-6, viscous_friction_N_m_s_per_rad: 82.6e-6, coulomb_friction_N_m: [9.26e-3, -14.5e-3]}
  joint_6: {gear_ratio: 76.686, rotor_inertia_kg_m2: 33.0e-6, viscous_friction_N_m_s_per_rad: 36.7e-6, coulomb_friction_N_m: [3.96e-3, -10.5e-3]}
