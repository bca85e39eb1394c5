# A 125-300 cc scooter with rider, modelled on the 300 cc class (Yamaha XMAX 300 / Honda SH300i:
# 169-180 kg wet, wheelbase 1.44-1.54 m; Honda PCX 125: 130 kg, 1.31 m). No single published
# data set: every value below is an engineering assumption scaled from the sport-tourer
# (config/vehicles/sport_tourer.yaml) and stated with its reasoning.
# Rider: 75 kg; upper body (trunk, head, arms) 42 kg, about 56 % of body mass (de Leva 1996
# segment fractions: trunk 43.5 %, head 6.9 %, part of the arms), lower body 33 kg.
name: scooter
main_body:
  mass_kg: 203.0        # 170 kg wet scooter (300 cc class) + 33 kg rider lower body
  cog_height_m: 0.48    # assumed: engine and fuel under the floor; Cossalter ch. 7 scooters 0.45-0.55
  inertia:
    xx_kgm2: 15.0       # assumed: sport-tourer 26.0 scaled by mass and CoG height squared
    yy_kgm2: 55.0       # assumed: sport-tourer 84.0 scaled by mass and wheelbase squared
    zz_kgm2: 42.0       # assumed: sport-tourer 57.9 scaled likewise
chest:
  mass_kg: 42.0          # 56 % of a 75 kg rider (de Leva 1996)
  joint_height_m: 0.80   # assumed: seat height 0.78-0.80 m (XMAX 0.795, SH300i 0.805), hips on it
  cog_above_joint_m: 0.27  # assumed: upright sitting posture, trunk CoG about 0.27 m above the hips
  inertia:
    xx_kgm2: 1.2        # assumed: Sharp & Limebeer 2001 chest (1.3 / 2.1 / 1.4) scaled to 42 kg
    yy_kgm2: 1.9
    zz_kgm2: 1.2
geometry:
  front_contact_ahead_m: 0.841   # wheelbase 1.45 m with 42 % of the load on the front (typical)
  rear_contact_behind_m: 0.609   # 0.42 * 1.45 m
tyres:
  front:
    cornering_stiffness_per_rad: 13.0  # assumed: small-section scooter tyre, below the sport front 16
    camber_stiffness_per_rad: 0.90     # assumed: Cossalter ch. 2, 0.8-1.0 for road tyres
    relaxation_length_m: 0.20          # assumed: shorter contact patch than the 17-inch tyres
    crown_radius_m: 0.055              # 120/70-15: about half the 120 mm section, rounded profile
    pneumatic_trail_m: 0.025           # assumed: smaller contact patch
    spin_inertia_kgm2: 0.30            # assumed: 15-inch wheel with tyre and disc
    rolling_radius_m: 0.270            # 120/70-15: (381 + 2 * 84) / 2 mm minus ~4 mm deflection
  rear:
    cornering_stiffness_per_rad: 12.0  # assumed, as front
    camber_stiffness_per_rad: 1.00     # assumed, as front
    relaxation_length_m: 0.20          # assumed, as front
    crown_radius_m: 0.065              # 140/70-14: about half the 140 mm section, rounded profile
    pneumatic_trail_m: 0.025           # assumed, as front
    spin_inertia_kgm2: 0.45            # assumed: 14-inch wheel plus CVT driven pulley and clutch
    rolling_radius_m: 0.272            # 140/70-14: (355.6 + 2 * 98) / 2 mm minus ~4 mm deflection
resistance:
  drag_area_m2: 0.60           # assumed: upright rider behind a screen (Cossalter ch. 4: 0.5-0.7)
  air_density_kgpm3: 1.2       # ISA sea level, 20 degC
  rolling_resistance_coeff: 0.018  # assumed: smaller wheels roll harder (Cossalter ch. 4)
