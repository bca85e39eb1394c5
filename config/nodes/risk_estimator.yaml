# risk_estimator node parameters (components/risk_estimator/risk_estimator_config.hpp,
# docs/risk_estimator.md).
health_period_s: 0.5
# Vehicle parameters (docs/model.md section 10), relative to this file's folder.
vehicle_file: ../vehicles/sport_tourer.yaml
# Other vehicles by vehicle_id, e.g.
# vehicle_overrides:
#   - vehicle_id: 2
#     vehicle_file: ../vehicles/scooter.yaml
# docs/model.md section 8: the window ahead. road_map's horizon (300 m, renewed at half use) always
# covers 150 m ahead of the vehicle, except before the road's end (HORIZON_SHORT).
preview_length_m: 150.0
# The current-acceleration preview's safe speed (safe_speed_mps): the largest speed at which the
# binding point's utilization stays <= this. The hazard-anchored advice uses the warning levels'
# hazard_utilization instead (risk_thresholds_file).
utilization_target: 1.0
# The warning levels (shared with warning_arbiter): the braking envelopes' reaction times,
# decelerations and hazard utilizations, relative to this file's folder.
risk_thresholds_file: ../risk.yaml
# How M ax is shared between the tyres: paper (mu_long,f = mu_long,r = ax / g) or
# brake_distribution (driving on the rear, braking front_brake_share on the front).
longitudinal_split: paper
# front_brake_share: 0.7   # brake_distribution only
# Unmatched VehicleStates / RoadPositions kept per vehicle while their partner is on its way.
join_buffer_size: 8
# The vehicle table (docs/system.md, "Vehicle tables"): at most max_vehicles tracked, [1, 1024]
# (the QoS profiles' max_instances); a newcomer to a full table takes the least recently used
# track's place. A vehicle nothing came for within vehicle_idle_expiry_s (0, 3600] is forgotten.
max_vehicles: 1024
vehicle_idle_expiry_s: 5.0
