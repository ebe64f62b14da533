# The moderate paper scenario with the friction given both ways: refused, not one silently taken (issue 22).
# The paper's experiment (Kaserer, Gattringer, Müller, section VI) with the moderate jerk limit i).
# Values the paper gives are marked [paper]; every other value is an assumption, with its reason.
scenario: paper_moderate
description: >
  Two Comau Racer 3 facing each other lift, carry and turn a 1.6 kg box held between their pads.

robots:
  - name: left
    urdf: ../../../examples/robots/racer3.urdf
    drives: ../../../examples/robots/racer3.drives.yaml          # assumed drive data (see the file)
    base_link: base_link
    tip_link: flange
    # Assumed layout: bases 1.1 m apart on the world x axis, facing each other, the box between them
    # at about shoulder height, well inside the 0.63 m reach.
    base_pose: {xyz_m: [-0.55, 0.0, 0.0], rpy_deg: [0, 0, 0]}
    # Assumed tool: F/T sensor and pad 6 cm long on the flange axis; the contact frame's x axis is the
    # pad normal pointing back at the robot (away from the object, section IV.C).
    tool_pose: {xyz_m: [0, 0, 0.06], rpy_deg: [0, 90, 0]}
    initial_q_deg: [0, 20, -65, 0, 45, 0]       # elbow up, wrist down: selects the IK branch
    limits:
      velocity_deg_s: [396, 405, 450, 540, 540, 810]          # [paper] Table I
      # Table I lists no acceleration limits: a_j = sqrt(v_j j_j) with the fast jerk ii), the largest
      # acceleration a jerk-limited motion reaches inside the velocity limit, so that velocity,
      # jerk, torque and power decide as in the paper's Fig. 6.
      acceleration_deg_s2: [23870, 24140, 25460, 27890, 27890, 34150]
      jerk_deg_s3: [2.5e5, 2.5e5, 2.5e5, 2.5e5, 2.5e5, 2.5e5]  # [paper] Table I, i) moderate
      torque_N_m: [328, 320, 145, 61, 61, 40]                  # [paper] Table I
      torque_speed: drives     # motor characteristic (assumed curve, see the drive file) [paper: velocity dependent]
  - name: right
    urdf: ../../../examples/robots/racer3.urdf
    drives: ../../../examples/robots/racer3.drives.yaml
    base_link: base_link
    tip_link: flange
    base_pose: {xyz_m: [0.55, 0.0, 0.0], rpy_deg: [0, 0, 180]}
    tool_pose: {xyz_m: [0, 0, 0.06], rpy_deg: [0, 90, 0]}
    initial_q_deg: [0, 20, -65, 0, 45, 0]
    limits:
      velocity_deg_s: [396, 405, 450, 540, 540, 810]
      acceleration_deg_s2: [23870, 24140, 25460, 27890, 27890, 34150]
      jerk_deg_s3: [2.5e5, 2.5e5, 2.5e5, 2.5e5, 2.5e5, 2.5e5]
      torque_N_m: [328, 320, 145, 61, 61, 40]
      torque_speed: drives

object:
  mass_kg: 1.6                                 # [paper]
  # [paper] principal moments about the COM. They satisfy Θx = Θy + Θz exactly: the inertia of a thin
  # plate in the y-z plane (about 0.17 m x 0.12 m). The paper gives no dimensions; the pads press on
  # the two large faces, here assumed 8 cm apart (the published Θ is kept as it is).
  inertia_kg_m2: [0.006, 0.002, 0.004]
  grasps:                                      # contact frames in the object (COM) frame
    - {r_SE_m: [-0.04, 0, 0], rpy_deg: [0, 0, 180]}   # left pad on the -x face, normal -x
    - {r_SE_m: [0.04, 0, 0], rpy_deg: [0, 0, 0]}      # right pad on the +x face, normal +x

contact:
  friction: {coefficient: 0.4, friction_angle_deg: 28}   # [paper] μ = 0.9 tan 28° = 0.479
  normal_force_N: {min: 80, max: 120}                      # [paper]
  # The paper's Δx = 12 mm with k1 = 1e4 N/m stands for 120 N, the upper bound of its own normal-force
  # band: at rest (36) would be active already, leaving no room for any acceleration along the grasp
  # axis. Assumed: Δx = 10 mm, 100 N, the middle of the band.
  grasp: {penetration_m: 0.010}

# Assumed path (the paper shows it only in its video): lift by 12 cm, carry 20 cm sideways and turn
# the box by 30° about the vertical, translation and rotation together, inside both workspaces.
path:
  interpolation: quintic_spline
  waypoints:
    - {xyz_m: [0.0, 0.00, 0.50], rpy_deg: [0, 0, 0]}
    - {xyz_m: [0.0, 0.10, 0.62], rpy_deg: [0, 0, 15]}
    - {xyz_m: [0.0, 0.20, 0.55], rpy_deg: [0, 0, 30]}

power_W: {min: -2000, max: 1200}               # [paper] overall power of both robots

planner: {N_s: 102, N_z: 1020, N_ch: 10, period_s: 0.0004, condition_limit: 100}   # [paper] grid and cycle

admittance:                                     # [paper] k_M = 1, ξ_i = 4, K_E
  k_M: 1
  xi: [4, 4, 4, 4, 4, 4]
  K_E: [10000, 8000, 8000, 500, 500, 500]
