# leanguard_dds: the one small shared DDS layer (participant from a validated profile, typed
# endpoints, WaitSet loop, signals, health publisher, common flags, the drop account, DDS
# Security credentials). Nodes link this; component libraries never do.
leanguard_library(leanguard_dds
  SOURCES clock.cpp profile_policy.cpp participant.cpp event_loop.cpp shutdown_signal.cpp
          health_publisher.cpp node_command_line.cpp node.cpp drop_counter.cpp security.cpp
          peer_health.cpp contract.cpp vehicle_filter.cpp
  PUBLIC_DEPS leanguard_idl leanguard_health leanguard_config CLI11::CLI11 spdlog::spdlog fastrtps
  PRIVATE_DEPS tinyxml2::tinyxml2)
