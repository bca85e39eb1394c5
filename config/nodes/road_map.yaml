# road_map node parameters (components/road_map/road_map_config.hpp, docs/road_map.md).
health_period_s: 0.5
# LeanGuard road YAML or ASAM OpenDRIVE (.xodr), relative to this file's folder.
road_file: ../roads/mountain_pass.yaml
# OpenDRIVE only: road_ids (driving order) and lane_id (default -1, first lane right).
# road_ids: ["1"]
# lane_id: -1
# Horizon on the absolute grid s = k * ds; floor(length / ds) + 1 <= 1024 (the IDL bound).
horizon_ds_m: 1.0
horizon_length_m: 300.0
# Reach at speed (docs/road_map.md): each horizon keeps at least the stopping distance of a rider
# reacting after this time and braking at this deceleration ahead of the vehicle. The LOW level's
# envelope (config/risk.yaml: low.reaction_time_s, low.deceleration_mps2) must fit inside it.
horizon_reach_reaction_time_s: 4.0
horizon_reach_deceleration_mps2: 2.5
# The vehicle table (docs/system.md, "Vehicle tables"): at most max_vehicles tracked, [1, 1024]
# (the QoS profiles' max_instances); a newcomer to a full table takes the least recently used
# track's place. A vehicle nothing came for within vehicle_idle_expiry_s (0, 3600] is forgotten.
max_vehicles: 1024
vehicle_idle_expiry_s: 5.0
