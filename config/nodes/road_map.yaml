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
