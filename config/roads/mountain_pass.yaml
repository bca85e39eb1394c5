# A longer, realistic mountain road (about 2.4 km): linked clothoid-arc-clothoid bends of
# radii 120, 80, 60, 50, 40 and a 20 m hairpin, left and right, an S-bend without a straight
# between its halves, climbing and descending grades, and favourable bank in the tighter
# bends (bank < 0 helps a left bend, > 0 a right bend: docs/model.md section 1 sign rule). Clothoid lengths
# follow the usual design rule R / 3 <= A = sqrt(R L) <= R, i.e. L ~ 25-50 m.
# Speed limits: 80 km/h on the open road, 50 km/h in the tight section, 30 km/h at the
# hairpin. Laid out so that no two parts more than 150 m apart in s come closer than 50 m
# (checked by road_tests).
name: mountain_pass
description: "2.4 km mountain road, bends R 20-120 m left and right, grades up to 6 deg"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.8, mu_y: 0.8, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 150.0, grade_deg: 3.0}
  # bend 1: left, R 120 m, 45 deg
  - {type: clothoid, length_m: 50.0, radius_end_m: 120.0, direction: left, grade_deg: 3.0}
  - {type: arc, radius_m: 120.0, direction: left, angle_deg: 21.127, grade_deg: 3.0}
  - {type: clothoid, length_m: 50.0, curvature_end_1pm: 0.0, grade_deg: 3.0}
  - {type: line, length_m: 120.0, grade_deg: 4.0}
  # bend 2: right, R 80 m, 70 deg, banked 3 deg
  - {type: clothoid, length_m: 45.0, radius_end_m: 80.0, direction: right, grade_deg: 4.0,
     bank_start_deg: 0.0, bank_end_deg: 3.0}
  - {type: arc, radius_m: 80.0, direction: right, angle_deg: 37.771, grade_deg: 4.0, bank_deg: 3.0}
  - {type: clothoid, length_m: 45.0, curvature_end_1pm: 0.0, grade_deg: 4.0,
     bank_start_deg: 3.0, bank_end_deg: 0.0}
  - {type: line, length_m: 80.0, grade_deg: 5.0}
  # bend 3: left, R 60 m, 90 deg, banked 4 deg
  - {type: clothoid, length_m: 40.0, radius_end_m: 60.0, direction: left, grade_deg: 5.0,
     bank_start_deg: 0.0, bank_end_deg: -4.0}
  - {type: arc, radius_m: 60.0, direction: left, angle_deg: 51.803, grade_deg: 5.0, bank_deg: -4.0}
  - {type: clothoid, length_m: 40.0, curvature_end_1pm: 0.0, grade_deg: 5.0,
     bank_start_deg: -4.0, bank_end_deg: 0.0}
  - {type: line, length_m: 100.0, grade_deg: 6.0, speed_limit_kph: 50}
  # hairpin: right, R 20 m, 160 deg, banked 5 deg, 30 km/h
  - {type: clothoid, length_m: 25.0, radius_end_m: 20.0, direction: right, grade_deg: 4.0,
     bank_start_deg: 0.0, bank_end_deg: 5.0, speed_limit_kph: 30}
  - {type: arc, radius_m: 20.0, direction: right, angle_deg: 88.38, grade_deg: 4.0, bank_deg: 5.0,
     speed_limit_kph: 30}
  - {type: clothoid, length_m: 25.0, curvature_end_1pm: 0.0, grade_deg: 4.0,
     bank_start_deg: 5.0, bank_end_deg: 0.0, speed_limit_kph: 30}
  - {type: line, length_m: 150.0, grade_deg: 5.0, speed_limit_kph: 50}
  # S-bend: left R 50 m then right R 50 m, curvature passing through zero in one clothoid
  - {type: clothoid, length_m: 35.0, radius_end_m: 50.0, direction: left, grade_deg: 3.0,
     speed_limit_kph: 50}
  - {type: arc, radius_m: 50.0, direction: left, angle_deg: 40.0, grade_deg: 3.0, speed_limit_kph: 50}
  - {type: clothoid, length_m: 70.0, curvature_end_1pm: -0.02, grade_deg: 2.0, speed_limit_kph: 50}
  - {type: arc, radius_m: 50.0, direction: right, angle_deg: 40.0, grade_deg: 1.0, speed_limit_kph: 50}
  - {type: clothoid, length_m: 35.0, curvature_end_1pm: 0.0, grade_deg: 0.0, speed_limit_kph: 50}
  - {type: line, length_m: 200.0, grade_deg: 0.0}
  # bend 5: right, R 40 m, 100 deg, banked 4 deg, the tightest open-road bend
  - {type: clothoid, length_m: 30.0, radius_end_m: 40.0, direction: right, grade_deg: -2.0,
     bank_start_deg: 0.0, bank_end_deg: 4.0, speed_limit_kph: 50}
  - {type: arc, radius_m: 40.0, direction: right, angle_deg: 57.03, grade_deg: -3.0, bank_deg: 4.0,
     speed_limit_kph: 50}
  - {type: clothoid, length_m: 30.0, curvature_end_1pm: 0.0, grade_deg: -3.0,
     bank_start_deg: 4.0, bank_end_deg: 0.0, speed_limit_kph: 50}
  - {type: line, length_m: 250.0, grade_deg: -4.0}
  # bend 6: left, R 80 m, 60 deg
  - {type: clothoid, length_m: 45.0, radius_end_m: 80.0, direction: left, grade_deg: -4.0}
  - {type: arc, radius_m: 80.0, direction: left, angle_deg: 27.771, grade_deg: -4.0}
  - {type: clothoid, length_m: 45.0, curvature_end_1pm: 0.0, grade_deg: -4.0}
  - {type: line, length_m: 150.0, grade_deg: -2.0}
  # bend 7: right, R 60 m, 50 deg
  - {type: clothoid, length_m: 40.0, radius_end_m: 60.0, direction: right, grade_deg: -2.0}
  - {type: arc, radius_m: 60.0, direction: right, angle_deg: 11.803, grade_deg: -2.0}
  - {type: clothoid, length_m: 40.0, curvature_end_1pm: 0.0, grade_deg: -2.0}
  - {type: line, length_m: 200.0, grade_deg: 0.0}
