# The DIP paper's simplifications (Chenane et al., IEEE ICNSC 2014, docs/model.md section 10):
# tyres of zero width (crown radius 0) and no wheel spin (spin inertia 0); every other value is
# the sport-tourer's (config/vehicles/sport_tourer.yaml, sources there). With these the steady
# turn roll is the point-mass atan(u^2 / (g R)) up to the small r^2 terms of docs/model.md section 7.
name: paper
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
tyres:
  front:
    cornering_stiffness_per_rad: 16.0  # docs/model.md section 10: k_alpha,f (Cossalter ch. 2, front 120/70)
    camber_stiffness_per_rad: 0.85     # docs/model.md section 10: k_gamma,f
    relaxation_length_m: 0.25          # docs/model.md section 10: sigma
    crown_radius_m: 0.0                # paper: tyres of zero width (t = 0)
    pneumatic_trail_m: 0.03            # docs/model.md section 10: tp
    spin_inertia_kgm2: 0.0             # paper: wheel spin omitted (i_w = 0)
    rolling_radius_m: 0.294            # docs/model.md section 10: R_w,f
  rear:
    cornering_stiffness_per_rad: 14.5  # docs/model.md section 10: k_alpha,r (rear 180/55)
    camber_stiffness_per_rad: 0.95     # docs/model.md section 10: k_gamma,r
    relaxation_length_m: 0.25          # docs/model.md section 10: sigma
    crown_radius_m: 0.0                # paper: tyres of zero width (t = 0)
    pneumatic_trail_m: 0.03            # docs/model.md section 10: tp
    spin_inertia_kgm2: 0.0             # paper: wheel spin omitted (i_w = 0)
    rolling_radius_m: 0.299            # docs/model.md section 10: R_w,r
resistance:
  # Not in docs/model.md section 10 (assumed): Cossalter ch. 4 gives Cd*A 0.45-0.60 m^2 for a touring
  # motorcycle with rider, rolling resistance 0.012-0.02 at road speeds.
  drag_area_m2: 0.50           # assumed, Cossalter ch. 4
  air_density_kgpm3: 1.2       # ISA sea level, 20 degC
  rolling_resistance_coeff: 0.015  # assumed, Cossalter ch. 4 (f_w at 2.5 bar, ~80 km/h)
