# leanguard_risk_estimator: the node's logic (validation, per-vehicle join of state, position
# and horizon, the risk library's answer as the wire's content) and its node config, pure C++
# on plain value types, so that the batch runner computes the same bits in-process. The node
# main only converts between it and the wire types, with risk_estimator_wire (generated types
# only, no DDS runtime), which the batch runner uses too.
leanguard_library(leanguard_risk_estimator
  SOURCES risk_estimator_core.cpp risk_estimator_config.cpp risk_estimator_wire.cpp
  PUBLIC_DEPS leanguard_risk leanguard_arbiter leanguard_tracking leanguard_fields leanguard_wire leanguard_config
    leanguard_idl)

leanguard_executable(risk_estimator_node OUTPUT_NAME risk_estimator SOURCES risk_estimator_main.cpp
  DEPS leanguard_risk_estimator leanguard_dds)
