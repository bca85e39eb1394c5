# leanguard_risk: docs/model.md sections 7-8 (admissible roll interval, preview) as a pure library.
leanguard_library(leanguard_risk
  SOURCES risk.cpp preview.cpp
  PUBLIC_DEPS leanguard_vehicle Eigen3::Eigen)
# The balance is evaluated some 10^3 times per assessment through small forward-mode jets;
# -O3 lets GCC inline and unroll the jet arithmetic (measured: about 1.5x on the bench).
# -fno-math-errno: sqrt inline, sin/cos fused into sincos; the library never reads errno.
# -fno-tree-slp-vectorize: GCC packs a jet's value and derivative into one SSE register and
# pays more in shuffles than it gains (bench: 51 -> 46 us median). Neither flag changes a result:
# no reassociation or contraction, each operation stays the same IEEE operation.
# Optimised builds only: a Debug build stays -O0 for the debugger.
target_compile_options(leanguard_risk PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>
                                              -fno-math-errno -fno-tree-slp-vectorize)
