# BAD: name given twice, at lines 3 and 44 (yaml-cpp alone would keep the first)
# The shipped sport_tourer.yaml without its comments, plus the repeated key.
name: sport_tourer
main_body:
  mass_kg: 225.5
  cog_height_m: 0.563
  inertia:
    xx_kgm2: 26.0
    yy_kgm2: 84.0
    zz_kgm2: 57.9
    xz_kgm2: 0.0
chest:
  mass_kg: 44.5
  joint_height_m: 0.78
  cog_above_joint_m: 0.25
  inertia:
    xx_kgm2: 1.3
    yy_kgm2: 2.1
    zz_kgm2: 1.4
geometry:
  front_contact_ahead_m: 0.760
  rear_contact_behind_m: 0.688
tyres:
  front:
    cornering_stiffness_per_rad: 16.0
    camber_stiffness_per_rad: 0.85
    relaxation_length_m: 0.25
    crown_radius_m: 0.064
    pneumatic_trail_m: 0.03
    spin_inertia_kgm2: 0.6
    rolling_radius_m: 0.294
  rear:
    cornering_stiffness_per_rad: 14.5
    camber_stiffness_per_rad: 0.95
    relaxation_length_m: 0.25
    crown_radius_m: 0.078
    pneumatic_trail_m: 0.03
    spin_inertia_kgm2: 0.8
    rolling_radius_m: 0.299
resistance:
  drag_area_m2: 0.50
  air_density_kgpm3: 1.2
  rolling_resistance_coeff: 0.015
name: sport_tourer_copy
