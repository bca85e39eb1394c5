# BAD: geometry.wheel_base_m is not a parameter
# Default vehicle: sport-tourer with rider (docs/model.md section 10). Derived from Cossalter,
# "Motorcycle Dynamics" (2nd ed.), table 7.2 (sport-tourer with rider), split into a main body
# (vehicle + rider's lower body) and the rider's chest; chest data after Sharp & Limebeer 2001
# ("A motorcycle model for stability and control analysis"). Lengths in m, masses in kg.
name: sport_tourer
main_body:
  mass_kg: 225.5        # docs/model.md section 10: Cossalter table 7.2 total minus the chest below
  cog_height_m: 0.563   # docs/model.md section 10: main-body CoG height above ground, upright
  inertia:
    xx_kgm2: 26.0       # docs/model.md section 10: roll inertia about the main-body CoG
    yy_kgm2: 84.0       # docs/model.md section 10: pitch inertia (breaks xx + zz >= yy by 0.1: rounding)
    zz_kgm2: 57.9       # docs/model.md section 10: yaw inertia
    xz_kgm2: 0.0        # docs/model.md section 2: product of inertia optional, default 0
chest:
  mass_kg: 44.5          # docs/model.md section 10: rider upper body (Sharp & Limebeer 2001)
  joint_height_m: 0.78   # docs/model.md section 10: hc, lean joint (hips) above ground
  cog_above_joint_m: 0.25  # docs/model.md section 10: lc, chest CoG above the joint
  inertia:
    xx_kgm2: 1.3        # docs/model.md section 10: Icx
    yy_kgm2: 2.1        # docs/model.md section 10: Icy
    zz_kgm2: 1.4        # docs/model.md section 10: Icz
geometry:
  front_contact_ahead_m: 0.760   # docs/model.md section 10: Lf (wheelbase 1.448 m)
  rear_contact_behind_m: 0.688   # docs/model.md section 10: Lr
  wheel_base_m: 1.448
tyres:
  front:
    cornering_stiffness_per_rad: 16.0  # docs/model.md section 10: k_alpha,f (Cossalter ch. 2, front 120/70)
    camber_stiffness_per_rad: 0.85     # docs/model.md section 10: k_gamma,f
    relaxation_length_m: 0.25          # docs/model.md section 10: sigma
    crown_radius_m: 0.064              # docs/model.md section 10: t_f
    pneumatic_trail_m: 0.03            # docs/model.md section 10: tp
    spin_inertia_kgm2: 0.6             # docs/model.md section 10: i_w,f
    rolling_radius_m: 0.294            # docs/model.md section 10: R_w,f
  rear:
    cornering_stiffness_per_rad: 14.5  # docs/model.md section 10: k_alpha,r (rear 180/55)
    camber_stiffness_per_rad: 0.95     # docs/model.md section 10: k_gamma,r
    relaxation_length_m: 0.25          # docs/model.md section 10: sigma
    crown_radius_m: 0.078              # docs/model.md section 10: t_r
    pneumatic_trail_m: 0.03            # docs/model.md section 10: tp
    spin_inertia_kgm2: 0.8             # docs/model.md section 10: i_w,r
    rolling_radius_m: 0.299            # docs/model.md section 10: R_w,r
resistance:
  # Not in docs/model.md section 10 (assumed): Cossalter ch. 4 gives Cd*A 0.45-0.60 m^2 for a touring
  # motorcycle with rider, rolling resistance 0.012-0.02 at road speeds.
  drag_area_m2: 0.50           # assumed, Cossalter ch. 4
  air_density_kgpm3: 1.2       # ISA sea level, 20 degC
  rolling_resistance_coeff: 0.015  # assumed, Cossalter ch. 4 (f_w at 2.5 bar, ~80 km/h)
