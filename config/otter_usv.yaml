# The Otter USV (Maritime Robotics, 2 m catamaran) exactly as T. I. Fossen's Python Vehicle
# Simulator defines it: vehicles/otter.py of 2024-03-11 (commit 61a8f41), class defaults,
# 25 kg payload. Values and formulas: seed 000 §1-§9 and ../shared/model/otter_hull_notes.md.
# Frames: body FRD about the CO (midships, centreline, waterline). SI units.
name: otter_usv
# model: 6dof          # optional: 6dof (default) | 3dof | 3dof_simplified (seed 001 §3.7, README)

constants:
  g: 9.81               # gravity [m/s^2], range [9.7, 9.9]
  rho: 1025.0           # water density: mass, hydrostatics, damping [kg/m^3], [990, 1050]
  rho_crossflow: 1026.0 # density hard-coded in PVS crossFlowDrag [kg/m^3], [990, 1050]

rigid_body:
  length: 2.0                         # L [m], (0, 100]
  beam: 1.08                          # B overall, used for R44 [m], (0, 50]
  mass: 55.0                          # m, hull only [kg], (0, 1e7]
  cg_hull: [0.2, 0.0, -0.2]           # r_g,hull from the CO, FRD [m], each within +-L
  gyration_ratios: [0.4, 0.25, 0.25]  # R44/B, R55/L, R66/L [-], (0, 1]
  payload_mass: 25.0                  # m_p [kg], [0, 1e7]
  payload_position: [0.05, 0.0, -0.35] # r_p from the CO, FRD [m]

hydrostatics:
  pontoon_beam: 0.25                # B_pont, one pontoon [m], (0, B]
  pontoon_offset: 0.395             # y_pont, centreline to pontoon centre [m], [0, B/2]
  waterplane_coefficient: 0.75      # C_w,pont [-], (0, 1]
  block_coefficient: 0.4            # C_b,pont [-], (0, 1]
  lcf: -0.2                         # x of the centre of flotation [m], [-L/2, L/2]
  longitudinal_inertia_factor: 0.8  # I_L = f 2 B_pont L^3 / 12 (PVS uses 0.8) [-], (0, 2]

hydrodynamics:
  added_mass_ratios: [0.1, 1.5, 1.0, 0.2, 0.8, 1.7]  # M_A = diag(r) diag(m,m,m,Ixx,Iyy,Izz) [-]
  max_speed: 3.0864          # U_max = 6 knots x 0.5144 [m/s], (0, 100]
  surge_drag_factor: 24.4    # X_u = -f g / U_max [kg/m], (0, 1e6]
  sway_time_constant: 1.0    # T_sway: Y_v = -M22 / T_sway [s], (0, 1e4]
  heave_damping_ratio: 0.3   # zeta_3: Z_w = -2 zeta_3 omega_3 M33 [-], [0, 2]
  roll_damping_ratio: 0.2    # zeta_4 [-], [0, 2]
  pitch_damping_ratio: 0.4   # zeta_5 [-], [0, 2]
  yaw_time_constant: 1.0     # T_yaw: N_r = -M66 / T_yaw [s], (0, 1e4]
  yaw_quadratic_factor: 10.0 # N_damp = -D66 (1 + f |r|) r [s/rad], [0, 1e3]
  crossflow_strips: 20       # strip theory: dx = L / strips, strips + 1 points [-], [1, 1000]

propellers:
  k_pos: 0.01108             # ahead thrust T = k_pos n|n|, one propeller (0.02216/2) [N s^2/rad^2]
  k_neg: 0.006445            # astern (0.01289/2) [N s^2/rad^2]
  max_thrust_ahead: 119.682  # 0.5 x 24.4 g: n_max = sqrt(T / k_pos) = 103.93 rad/s [N]
  max_thrust_astern: 66.708  # 0.5 x 13.6 g: n_min = -sqrt(T / k_neg) = -101.74 rad/s [N]
  time_constant: 0.1         # T_n, first-order speed lag (PVS 2024; 1.0 before) [s], (0, 100]
  lateral_offset: 0.395      # |y| of each propeller [m]; n1 port, n2 starboard

ballast:
  model: payload_weight      # payload_weight (PVS 2023+: weight wrench g_0 added) |
                             # trim_moment (seed 000 §9, PVS 2021: pitch moment subtracted)
  trim_setpoint: 280.0       # trim_moment only: steady moment [N m]
  trim_time_constant: 5.0    # trim_moment only: first-order time constant [s], > 0
  trim_initial: 0.0          # trim_moment only: value at t = 0 [N m]

# Wind on the hull above water (hull_windage.h; not part of Fossen's Otter, which has no wind).
# Areas estimated from the Otter's size (L 2.0 m, B 1.08 m, seed 000 §1): pontoons about
# 0.3 m above the water and a 0.8 m x 0.25 m housing on the deck. Coefficients: Blendermann
# (1994), "speed boat", as tabulated in Fossen (2021) table 10.2 (MSS blendermann94.m).
# include_still_air false: X_u = -24.4 g / U_max is the Otter's whole resistance at top speed,
# air drag included, so only what the wind adds is applied; in still air the boat is exactly
# Fossen's.
windage:
  include_still_air: false        # see above
  frontal_area: 0.30              # A_F [m^2], > 0
  lateral_area: 0.80              # A_L [m^2], > 0
  lateral_centroid_height: 0.22   # s_H above the waterline [m], > 0
  lateral_centroid_x: 0.0         # s_L ahead of the CO [m], within +-L_oa/2
  length_overall: 2.0             # L_oa [m]
  transverse_drag: 0.90           # CD_t [-]
  longitudinal_drag_bow: 0.55     # CD_l,AF(0): wind from ahead [-]
  longitudinal_drag_stern: 0.60   # CD_l,AF(pi): wind from astern [-]
  cross_force: 0.60               # delta [-], [0, 1]
  roll_moment_factor: 1.1         # kappa [-]
