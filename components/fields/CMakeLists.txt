# leanguard_fields: one field table per wire type, the plain struct the cores use for it, and the
# generic functions that walk a table (conversions, checks, comparisons); the one set of bounds
# bus samples are checked against (ValidationLimits). Headers only, no generated types and no
# DDS: the pure libraries use it on their structs, components/wire instantiates it on the
# generated types (docs/architecture.md, "Field tables").
leanguard_header_library(leanguard_fields)
