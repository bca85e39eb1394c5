# leanguard_wire: the wire types' fields in one list per type (for CSV recording, trace merging
# and comparisons), enum names, and a CSV writer. Uses the generated types, not the DDS runtime.
leanguard_library(leanguard_wire
  SOURCES wire_fields.cpp csv_writer.cpp trace_columns.cpp plant_trace.cpp
  PUBLIC_DEPS leanguard_idl)
