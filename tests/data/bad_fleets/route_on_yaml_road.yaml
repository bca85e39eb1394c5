# line 7
# key vehicles[0].route
name: route_on_yaml_road
vehicles:
  - id: 1
    scenario: ../../../config/scenarios/too_fast_bend.yaml
    route: ../../../config/scenarios/../routes/consecutive_roads.yaml
