# leanguard_wire: the field tables (components/fields) on the generated types: conversions to and
# from the cores' structs, CSV recording and reading, comparisons, the trace's columns; enum
# names. Uses the generated types, not the DDS runtime.
leanguard_library(leanguard_wire
  SOURCES wire_fields.cpp csv_writer.cpp csv_reader.cpp trace_columns.cpp plant_trace.cpp
  PUBLIC_DEPS leanguard_fields leanguard_idl)
