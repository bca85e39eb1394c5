# line 9
# key generate[0].vehicle_files
name: bad_vehicle_file
generate:
  - count: 3
    first_id: 1
    scenario: ../../../config/scenarios/too_fast_bend.yaml
    duration_s: 5.0
    vehicle_files: [../../../config/scenarios/../vehicles/scooter.yaml, no_such_vehicle.yaml]
